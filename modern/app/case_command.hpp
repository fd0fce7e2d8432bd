// case_command.hpp - what the subcommands that study one case file
// (converge, trim) share: the --variant override and the mapping of their
// errors to the exit codes of commands.hpp.
#pragma once

#include <exception>
#include <iostream>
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
  cmd->add_option("--variant", variant, "override [model] variant")->check(CLI::IsMember({"legacy", "reference"}));
}

// Replaces the case's [model] by the preset --variant names, if any.
inline void apply_variant(vlmfig::Case& c, const std::string& variant) {
  if (variant == "legacy") c.model = vlmfig::model_preset(vlmfig::Variant::legacy);
  if (variant == "reference") c.model = vlmfig::model_preset(vlmfig::Variant::reference);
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
