// io/diff.hpp - field-by-field comparison of two vlmfig-result/1 JSON
// documents (`vlmfig diff OLD.json NEW.json [--rtol R] [--atol A]`).
//
// Numbers are equal when |new - old| <= atol + rtol * max(|old|, |new|);
// strings, booleans and nulls must be identical; a key or array element
// present on one side only is a difference. Paths read like
// `points[0].wake.residual_deg`.
//
// Ignore patterns (DiffOptions::ignore) name a field and everything under
// it: a path (`solver`, `points[0].wake`), with `[*]` for any index and `*`
// for any key (`points[*].strips`, `points[*].*.residual_deg`); a bare key
// (`strips`) matches that key at any depth; a pattern ending in '.' or '['
// is a prefix. A pattern that matches no field of either document is an
// error (DiffInputError): a typo must not pass as "equal".
// coefficients_only compares only each point's operating point, force and
// moment coefficients and derivatives (not strips, wake, rcond, geometry).
//
// The report (format_diff) is summary first: one line per field with the
// indices as [*] (points[*].CL, points[*].strips[*].circulation): how many
// differ, the largest difference and where; the field-by-field lines only
// with DiffOptions::detail (`vlmfig diff --detail`). Two folders
// (diff_result_dirs) pair their *.json files by name and summarise per
// field over all files, the largest difference named FILE:PATH.
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace vlmfig::io {

class DiffInputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct DiffOptions {
  double rtol = 1e-9;
  double atol = 1e-12;
  std::vector<std::string> ignore;  // patterns of fields to skip (above)
  bool coefficients_only = false;
  bool detail = false;  // format_diff: also every differing field, one line each
};

struct FieldDiff {
  std::string path;
  std::string old_value, new_value;  // JSON text, "(missing)" when absent
  double abs_diff = 0.0, rel_diff = 0.0;
  bool numeric = false;
};

struct DiffResult {
  std::vector<FieldDiff> differences;  // beyond tolerance, document order
  int compared_numbers = 0;
  int numbers_within = 0;       // numbers equal within tolerance
  double max_rel_within = 0.0;  // largest relative difference that was within tolerance
  double max_rel_beyond = 0.0;  // largest relative difference of the numbers that differ
  bool equal() const { return differences.empty(); }
};

// One line of the summary: the differing fields that share `field` (their
// path with every index as [*]), the largest relative difference among them
// and where it is (`where`: the path, prefixed "FILE:" in a folder diff).
struct FieldSummary {
  std::string field;
  int count = 0;
  bool numeric = false;  // at least one differing number (else only values/keys differ)
  double max_rel = 0.0, max_abs = 0.0;  // the largest relative difference, and the absolute one at that place
  std::string where, old_value, new_value;
};

// The summary of one or more diffs, largest relative difference first.
std::vector<FieldSummary> summarize(const std::vector<std::pair<std::string, const DiffResult*>>& diffs);

// Two folders: every *.json file of either, paired by name.
struct DirDiff {
  std::vector<std::pair<std::string, DiffResult>> files;  // in both, by name
  std::vector<std::string> only_old, only_new;
  bool equal() const;
};
// Throws DiffInputError (not a folder, a file that is not a result, no
// *.json in either folder).
DirDiff diff_result_dirs(const std::string& old_dir, const std::string& new_dir, const DiffOptions& opt = {});
std::string format_dir_diff(const DirDiff& d, const std::string& old_name, const std::string& new_name,
                            const DiffOptions& opt);

// Throws DiffInputError unless both are vlmfig-result/1 documents.
DiffResult diff_results(const nlohmann::json& old_doc, const nlohmann::json& new_doc, const DiffOptions& opt = {});
// Reads and parses a file; throws DiffInputError (missing file, not JSON,
// schema mismatch) with a message naming the file.
nlohmann::json read_result_file(const std::string& path);
// Human-readable report; `old_name`/`new_name` label the sides: the summary
// per field, every differing field only with opt.detail, then the verdict.
std::string format_diff(const DiffResult& d, const std::string& old_name, const std::string& new_name,
                        const DiffOptions& opt);

}  // namespace vlmfig::io
