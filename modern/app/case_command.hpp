// case_command.hpp - what the subcommands that study one case file
// (converge, trim) share: the --variant override and the mapping of their
// errors to the exit codes of commands.hpp.
#pragma once

#include <unistd.h>

#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "output.hpp"
#include "vlmfig/analysis.hpp"  // InputError
#include "vlmfig/case.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/lifting_line.hpp"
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

// The options every subcommand that writes a result shares (README, "Common
// options"): --format (of `formats`, the first the default), -o/--output,
// --quiet (no progress and no warnings on stderr; errors still) and, where a
// command reports progress, --progress (on stderr even when it is not a
// terminal).
struct CommonOptions {
  std::string format, output;
  bool quiet = false, progress = false;
  // Progress lines wanted: not --quiet, and --progress or stderr a terminal.
  bool show_progress() const;
};
inline bool CommonOptions::show_progress() const { return !quiet && (progress || ::isatty(2)); }
inline void add_common_options(CLI::App* cmd, CommonOptions& o, const std::vector<std::string>& formats,
                               bool with_progress) {
  o.format = formats.front();
  cmd->add_option("--format", o.format, "output format")->check(CLI::IsMember(formats))->capture_default_str();
  cmd->add_option("-o,--output", o.output, "output file (default: stdout); written atomically");
  cmd->add_flag("--quiet", o.quiet, "no progress and no warnings on stderr (errors still)");
  if (with_progress) cmd->add_flag("--progress", o.progress, "show progress on stderr even when it is not a terminal");
}

// Warnings of a case about to be run by [model] method (printed unless
// --quiet): the lifting line's own, and what it does not compute.
inline std::vector<std::string> method_warnings(const vlmfig::Case& c) {
  std::vector<std::string> w = vlmfig::lifting_line_warnings(c);
  if (c.method == vlmfig::Method::lifting_line && c.derivatives.alpha)
    w.push_back("[derivatives] alpha = true: the lifting line computes no alpha derivatives (dCL/dalpha, "
                "dCM/dalpha are absent from its result); difference two alphas of the sweep, or use "
                "method = \"vortex_lattice\"");
  if (c.method == vlmfig::Method::lifting_line && c.derivatives.flaps && !c.flaps.empty())
    w.push_back("[derivatives] flaps = true: the lifting line computes no flap derivatives (dCL/ddelta, "
                "dCM/ddelta are absent from its result); difference two deflections of the sweep, or use "
                "method = \"vortex_lattice\"");
  return w;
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
