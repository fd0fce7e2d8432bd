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

// Throws DiffInputError unless both are vlmfig-result/1 documents.
DiffResult diff_results(const nlohmann::json& old_doc, const nlohmann::json& new_doc, const DiffOptions& opt = {});
// Reads and parses a file; throws DiffInputError (missing file, not JSON,
// schema mismatch) with a message naming the file.
nlohmann::json read_result_file(const std::string& path);
// Human-readable report; `old_name`/`new_name` label the sides. Beyond 10
// differences it ends with their count per field, indices as [*].
std::string format_diff(const DiffResult& d, const std::string& old_name, const std::string& new_name,
                        const DiffOptions& opt);

}  // namespace vlmfig::io
