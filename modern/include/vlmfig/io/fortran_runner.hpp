// io/fortran_runner.hpp - `--solver fortran`: run build/bin/vlmfig-legacy.
#pragma once

#include <filesystem>
#include <map>
#include <string>

#include "vlmfig/analysis.hpp"

namespace vlmfig::io {

// key=value lines of the port's result file (schema vlmfig-legacy-result/1).
std::map<std::string, std::string> parse_legacy_result(const std::string& text);

// The executable next to `self` (the running vlmfig binary).
std::filesystem::path locate_legacy_executable(const std::filesystem::path& self);

// Throws CaseError (key, value, rule) when the case is invalid or beyond
// the 1990 program (fortran_port_issues), and InputError when the wing
// touches the ground at a point; both are bad input (CLI exit 2).
void check_fortran_case(const Case& c);

// Runs every operating point through the Fortran port after
// check_fortran_case; throws std::runtime_error with a clear message when
// the port fails.
Result run_fortran(const Case& c, const std::filesystem::path& executable);

}  // namespace vlmfig::io
