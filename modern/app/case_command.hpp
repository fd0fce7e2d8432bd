// case_command.hpp - what the subcommands that study one case file
// (converge, trim) share: the --variant override and the mapping of their
// errors to the exit codes of commands.hpp.
#pragma once

#include <exception>
#include <iostream>
#include <optional>
#include <string>

#include "commands.hpp"
#include "output.hpp"
#include "vlmfig/analysis.hpp"  // InputError
#include "vlmfig/case.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/model.hpp"

namespace vlmfig::cli {

// --variant legacy|reference (empty: the case's [model]).
inline void add_variant_option(CLI::App* cmd, std::string& variant) {
  cmd->add_option("--variant", variant,
                  "start [model] from this preset, then apply the case's own [model] switches")
      ->check(CLI::IsMember({"legacy", "reference"}));
}

// The preset --variant names (nullopt: the case's own [model] variant), for
// io::read_case_file, which applies the case's own switches on top of it.
inline std::optional<vlmfig::Variant> variant_override(const std::string& variant) {
  if (variant == "legacy") return vlmfig::Variant::legacy;
  if (variant == "reference") return vlmfig::Variant::reference;
  return std::nullopt;
}

// Runs `body` (returning the exit code) for `vlmfig NAME CASE ...`: a bad
// case (vlmfig::InputError, io::CaseError) prints "vlmfig NAME: CASE:
// message" and exits 2; unwritable output (OutputError) prints "vlmfig NAME:
// message" and exits 2; any other failure prints that and exits 1.
template <class Body>
int run_case_command(const char* name, const std::string& case_file, Body&& body) {
  try {
    return body();
  } catch (const vlmfig::InputError& e) {
    std::cerr << "vlmfig " << name << ": " << case_file << ": " << e.what() << "\n";
    return 2;
  } catch (const OutputError& e) {
    std::cerr << "vlmfig " << name << ": " << e.what() << "\n";
    return 2;
  } catch (const vlmfig::io::CaseError& e) {
    std::cerr << "vlmfig " << name << ": " << case_file << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "vlmfig " << name << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace vlmfig::cli
