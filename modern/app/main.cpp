// vlmfig CLI: parse, dispatch to the chosen subcommand. No physics here.
//
// Each subcommand lives in its own cmd_<name>.cpp and registers itself
// (commands.hpp); `vlmfig --help` lists them, `vlmfig SUBCOMMAND --help`
// their options with units and defaults.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>

#include "commands.hpp"

namespace {
std::filesystem::path self_path(const char* argv0) {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path(argv0) : p;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vlmfig - vortex-lattice method for delta wings with flaps in ground effect (NASA CR-185572)"};
  app.require_subcommand(1);
  const vlmfig::cli::Context ctx{self_path(argv[0])};
  auto factories = vlmfig::cli::registry();
  std::stable_sort(factories.begin(), factories.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::pair<CLI::App*, vlmfig::cli::Runner>> commands;
  for (const auto& f : factories) commands.push_back(f.second(app, ctx));

  CLI11_PARSE(app, argc, argv);
  for (const auto& [sub, runner] : commands)
    if (*sub) return runner();
  return 2;
}
