// commands.hpp - how a subcommand joins the vlmfig CLI.
//
// Each cmd_<name>.cpp defines a factory that adds its subcommand (options
// with units and defaults in the help text) to the app and returns the
// function to run when that subcommand was chosen, and registers it with
// VLMFIG_REGISTER_COMMAND. main.cpp knows no subcommand by name.
//
// Exit codes (all subcommands): 0 success, 1 computation failed or (diff)
// results differ, 2 bad input or unwritable output, 3 a requested strict
// condition failed (run --strict).
#pragma once

#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace vlmfig::cli {

struct Context {
  std::filesystem::path self;  // this executable (to find vlmfig-legacy beside it)
  std::vector<std::string> args;  // the command line as given (run: the --resume command it prints)
};

using Runner = std::function<int()>;
// Adds the subcommand to `app`; returns it and its runner.
using Factory = std::pair<CLI::App*, Runner> (*)(CLI::App& app, const Context& ctx);

inline std::vector<std::pair<int, Factory>>& registry() {
  static std::vector<std::pair<int, Factory>> r;
  return r;
}
// `order` fixes the position in --help (static initialisation order across
// files is unspecified).
inline bool register_command(int order, Factory f) {
  registry().emplace_back(order, f);
  return true;
}

}  // namespace vlmfig::cli

#define VLMFIG_REGISTER_COMMAND(order, factory)                         \
  [[maybe_unused]] static const bool vlmfig_registered_##factory##_ = \
      ::vlmfig::cli::register_command(order, factory)
