// report/report.hpp - `vlmfig report [--out reports/]`: reports/accuracy.md
// and its SVG plots, generated in one go from validation_data/, the golden
// case matrix (tests/golden/cases/*.toml) and the engines. Deterministic:
// no timestamps or machine paths, fixed number formatting, independent of
// the thread count. Never edit the output by hand.
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace vlmfig::report {

struct ReportOptions {
  std::filesystem::path root;        // repository root (validation_data/, tests/golden/cases/)
  std::filesystem::path legacy_exe;  // build/bin/vlmfig-legacy
  int threads = 0;                   // 0: hardware concurrency (results do not depend on it)
};

// File name (relative to the output directory) -> content.
std::map<std::string, std::string> generate_report(const ReportOptions& opt);

// Writes the files into `out_dir` (created if needed); returns the names.
std::map<std::string, std::string> write_report(const ReportOptions& opt, const std::filesystem::path& out_dir);

// The repository root: the first of `start` and its parents holding
// validation_data/ and tests/golden/cases/; empty when none.
std::filesystem::path find_repository_root(const std::filesystem::path& start);

}  // namespace vlmfig::report
