// vlmfig CLI: parse, dispatch to the chosen subcommand. No physics here.
//
// Each subcommand lives in its own cmd_<name>.cpp and registers itself
// (commands.hpp); `vlmfig --help` lists them, `vlmfig SUBCOMMAND --help`
// their options with units and defaults.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <string>

#include "commands.hpp"
#include "vlmfig_version.hpp"  // generated at configure time (top-level CMakeLists.txt)

namespace {
std::filesystem::path self_path(const char* argv0) {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path(argv0) : p;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vlmfig - vortex-lattice method for delta wings with flaps in ground effect (NASA CR-185572)"};
  // "vlmfig 0.1.0 (git 2e836ac-dirty)": CMake project VERSION and `git
  // describe --always --dirty` at configure time ("unknown" outside git).
  app.set_version_flag("--version", std::string("vlmfig ") + VLMFIG_VERSION + " (git " + VLMFIG_GIT_REVISION + ")",
                       "print the version and git revision and exit");
  app.require_subcommand(1);
  const vlmfig::cli::Context ctx{self_path(argv[0]), std::vector<std::string>(argv, argv + argc)};
  auto factories = vlmfig::cli::registry();
  std::stable_sort(factories.begin(), factories.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::pair<CLI::App*, vlmfig::cli::Runner>> commands;
  for (const auto& f : factories) commands.push_back(f.second(app, ctx));

  // Bad options are bad input: exit 2 (--help and --version exit 0).
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  for (const auto& [sub, runner] : commands)
    if (*sub) return runner();
  return 2;
}
