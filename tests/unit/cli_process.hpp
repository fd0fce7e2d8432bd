// cli_process.hpp - running the real CLI from a test (cli_run_test,
// cli_output_test): a shell command with its stdout captured and its
// stderr read back from a file in the test's scratch directory, and the
// small file helpers those tests share.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace vlmfig_test {

struct Cli {
  int status;            // exit code (a shell reports a signalled child as 128 + signal), or -1
  std::string out, err;  // stdout, stderr
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::filesystem::path write(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

// Single-quoted for the shell (the scratch paths hold no quote).
inline std::string q(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

// `sh -c "COMMAND 2>DIR/stderr.txt"` (popen): stdout captured, stderr read
// back and the file removed.
inline Cli run_sh(const std::string& command, const std::filesystem::path& dir) {
  const std::filesystem::path err = dir / "stderr.txt";
  const std::string cmd = command + " 2>" + q(err);
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while (p && (n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
  const int st = p ? pclose(p) : -1;
  Cli c{WIFEXITED(st) ? WEXITSTATUS(st) : -1, out, slurp(err)};
  std::filesystem::remove(err);
  return c;
}

}  // namespace vlmfig_test
