// io/writers.hpp - JSON ("vlmfig-result/1"), CSV and table writers, and the
// exact inverse of the JSON writer (result_from_json) that `vlmfig merge` and
// `vlmfig run --resume` use to rebuild a result from shard files or a
// journal: to_json(result_from_json(to_json(r))) == to_json(r) (doubles are
// written with the shortest round-trip representation and read back exactly).
//
// Every writer refuses a result holding NaN or Inf anywhere (the error names
// the field path); nothing is written then.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "vlmfig/analysis.hpp"

namespace vlmfig::io {

inline constexpr const char* kResultSchema = "vlmfig-result/1";

// Condition-number thresholds reported with every result. A point whose
// reciprocal 1-norm condition estimate is below kRcondWarnBelow gets a
// warning: the LU solution's relative error is bounded by about eps/rcond =
// 2.2e-16/1e-10 = 2e-6, so fewer than ~5 significant digits of the
// circulation are guaranteed (the lattices of docs/case-format.md have rcond
// around 1e-2..1e-4). Below DenseSolver::kMinRcond (1e-14, eps/rcond ~ 2e-2)
// the solve is refused as numerically singular.
inline constexpr double kRcondWarnBelow = 1e-10;

// A non-finite value in a result (the message names the field).
class NonFiniteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Run metadata the CLI adds to a result (absent from to_json(r) alone).
struct ShardInfo {
  int index = 1;  // K of --shard K/N (1-based)
  int count = 1;  // N
  std::size_t total_points = 0;  // points of the whole sweep
};
struct ResultMeta {
  std::string case_fingerprint;    // "" = not written
  std::optional<ShardInfo> shard;  // written only for a shard's output
  std::string title = {};          // the case's title; "" = not written (= {}: aggregates without it need no initializer)
  // Every [model] switch the result was computed with (model_json); null =
  // not written. The CLI writes it: a --variant run records the preset with
  // the case's own switches applied on top.
  nlohmann::json model = {};
};

// {"leading_edge": "sharp", "<switch>": bool, ...}: every switch of `m`.
nlohmann::json model_json(const Model& m);

// "fnv1a64:<16 hex digits>": FNV-1a (64 bit) of `bytes`. Guards records
// against accidental change (an edit, a torn copy), not against forgery.
std::string record_checksum(std::string_view bytes);

// A shard's output (meta.shard set) carries "points_checksum", the
// record_checksum of its "points" array as compact JSON; vlmfig merge
// checks it.
nlohmann::json to_json(const Result& r);
nlohmann::json to_json(const Result& r, const ResultMeta& meta);
nlohmann::json point_to_json(const PointResult& p);
std::string write_json(const Result& r);
// With the CLI's metadata (case fingerprint, shard); a separate name keeps
// write_json a single function (usable as a function pointer).
std::string write_json_meta(const Result& r, const ResultMeta& meta);
std::string write_csv(const Result& r);
std::string write_table(const Result& r);

// Throws NonFiniteError naming the first non-finite number (path like
// `result.points[3].strips[1].downwash`).
void require_finite(const nlohmann::json& j, const std::string& path);

// Inverses of to_json / point_to_json; throw std::runtime_error naming the
// missing or mistyped field.
PointResult point_from_json(const nlohmann::json& j);
Result result_from_json(const nlohmann::json& j);
ResultMeta meta_from_json(const nlohmann::json& j);

}  // namespace vlmfig::io
