// Runs an executable of the Fortran port in a fresh scratch directory and
// reads back what it wrote: the key=value result file (vlmfig-legacy-result/1),
// the OUT report of unit 9 (fort.9), the exit code and stderr.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <unistd.h>

#include "scratch.hpp"

namespace vlmfig_test {

struct LegacyRun {
  int exit_code = -1;
  std::map<std::string, std::string> result;  // empty when no result file
  std::string out_report;                     // fort.9 bytes
  std::string result_bytes;                   // result.txt bytes
  std::string stderr_text;
  std::filesystem::path dir;

  bool has(const std::string& key) const { return result.count(key) != 0; }
  double num(const std::string& key) const {
    auto it = result.find(key);
    if (it == result.end()) throw std::runtime_error("no key " + key + " in result");
    return std::stod(it->second);
  }
  const std::string& str(const std::string& key) const {
    auto it = result.find(key);
    if (it == result.end()) throw std::runtime_error("no key " + key + " in result");
    return it->second;
  }
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return {};
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline std::map<std::string, std::string> parse_key_values(const std::string& text) {
  std::map<std::string, std::string> kv;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    auto trim = [](std::string s) {
      const auto b = s.find_first_not_of(" \t");
      const auto e = s.find_last_not_of(" \t\r");
      return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
    };
    kv[trim(line.substr(0, eq))] = trim(line.substr(eq + 1));
  }
  return kv;
}

// scratch_dir(tag): scratch.hpp (under the build tree, removed at exit).

// Runs `exe [case.nml] [args]` inside a scratch directory; the namelist text,
// when given, is written to case.nml there first.
inline LegacyRun run_legacy(const std::string& exe, const std::string& nml_text,
                            const std::string& tag, const std::string& args = "") {
  LegacyRun run;
  run.dir = scratch_dir(tag);
  std::string cmd = "cd '" + run.dir.string() + "' && '" + exe + "'";
  if (!nml_text.empty()) {
    std::ofstream(run.dir / "case.nml") << nml_text;
    cmd += " case.nml";
  }
  if (!args.empty()) cmd += " " + args;
  cmd += " > stdout.txt 2> stderr.txt";
  const int status = std::system(cmd.c_str());
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  run.stderr_text = slurp(run.dir / "stderr.txt");
  run.out_report = slurp(run.dir / "fort.9");
  run.result_bytes = slurp(run.dir / "result.txt");
  if (!run.result_bytes.empty()) run.result = parse_key_values(run.result_bytes);
  return run;
}

}  // namespace vlmfig_test
