// io/diff.hpp - field-by-field comparison of two vlmfig-result/1 JSON
// documents (`vlmfig diff OLD.json NEW.json [--rtol R] [--atol A]`).
//
// Numbers are equal when |new - old| <= atol + rtol * max(|old|, |new|);
// strings, booleans and nulls must be identical; a key or array element
// present on one side only is a difference. Paths read like
// `points[0].wake.residual_deg`.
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
  std::vector<std::string> ignore;  // exact paths (or path prefixes ending in '.') to skip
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
  double max_rel_within = 0.0;  // largest relative difference that was within tolerance
  bool equal() const { return differences.empty(); }
};

// Throws DiffInputError unless both are vlmfig-result/1 documents.
DiffResult diff_results(const nlohmann::json& old_doc, const nlohmann::json& new_doc, const DiffOptions& opt = {});
// Reads and parses a file; throws DiffInputError (missing file, not JSON,
// schema mismatch) with a message naming the file.
nlohmann::json read_result_file(const std::string& path);
// Human-readable report; `old_name`/`new_name` label the sides.
std::string format_diff(const DiffResult& d, const std::string& old_name, const std::string& new_name,
                        const DiffOptions& opt);

}  // namespace vlmfig::io
