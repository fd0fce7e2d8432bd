// io/sweep.hpp - sweeps that scale and lose no work: case fingerprints,
// shards (`vlmfig run --shard K/N`, `vlmfig merge`), the journal of
// completed points (`OUTPUT.partial`, `vlmfig run --resume`) and the
// progress line. docs/sweeps.md describes the workflow.
//
// Shard K of N (1-based K) computes the sweep points whose index i (sweep
// order of operating_points(), 0-based) has i % N == K - 1: round robin, so
// every shard gets a similar mix of cheap and expensive points.
//
// The journal is JSON lines: a header line {"journal": "vlmfig-journal/1",
// "case_fingerprint", "shard", "total_points"} then one point_to_json() line
// per completed point, appended and fsync'ed as each point completes. A
// killed run leaves at most its last line incomplete; read_journal ignores an
// incomplete final line (the point is recomputed) and refuses any other
// damage.
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "vlmfig/analysis.hpp"
#include "vlmfig/io/writers.hpp"

namespace vlmfig::io {

inline constexpr const char* kJournalSchema = "vlmfig-journal/2";

// Bad sharding, merge or journal input (the CLI exits with 2).
class SweepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "fnv1a64:<16 hex digits>" of the case file bytes, the effective variant,
// the solver and the program version: runs with the same fingerprint compute
// the same points.
std::string case_fingerprint(std::string_view case_bytes, Variant variant, std::string_view solver,
                             std::string_view program_version);

struct ShardSpec {
  int index = 1;  // K, 1-based
  int count = 1;  // N
};
// "K/N" with 1 <= K <= N; throws SweepError naming the value and the rule.
ShardSpec parse_shard(std::string_view text);
inline bool in_shard(std::size_t point_index, const ShardSpec& s) {
  return point_index % static_cast<std::size_t>(s.count) == static_cast<std::size_t>(s.index - 1);
}
std::size_t shard_size(std::size_t total_points, const ShardSpec& s);

struct JournalHeader {
  std::string case_fingerprint;
  std::optional<ShardInfo> shard;
  std::size_t total_points = 0;
};
struct Journal {
  JournalHeader header;
  std::vector<PointResult> points;  // in file order
  bool dropped_incomplete_tail = false;
};

std::string journal_header_line(const JournalHeader& h);
// Throws NonFiniteError for a point holding NaN or Inf.
std::string journal_point_line(const PointResult& p);
// A point line back; std::runtime_error when it is not such a record or its
// checksum does not match its text.
PointResult parse_journal_point_line(const std::string& line);
// "" when the point's operating point (alpha, h/b, flaps) is exactly
// `expected` (the sweep point of its index), else what differs.
std::string operating_point_mismatch(const PointResult& p, const OperatingPoint& expected);
// Throws SweepError (`source` names the file in the message).
Journal parse_journal(const std::string& text, const std::string& source);

// True when another process holds the lock of the journal at `path` (a
// JournalWriter keeps an exclusive flock on its file while it runs).
bool journal_in_use(const std::string& path);

// Appends lines to a journal file, each followed by fsync; holds an
// exclusive flock on it (journal_in_use).
class JournalWriter {
 public:
  // Writes `initial` (the header and any points kept from a previous run)
  // to a temporary file, fsyncs and renames it over `path` (so an existing
  // journal is replaced whole or not at all), then keeps it open to append.
  // Throws SweepError when the file cannot be written.
  JournalWriter(std::string path, const std::string& initial);
  JournalWriter(const JournalWriter&) = delete;
  JournalWriter& operator=(const JournalWriter&) = delete;
  ~JournalWriter();
  void append(const std::string& line);  // line without its newline
  // Closes and deletes the journal (the final output is written).
  void remove();

 private:
  std::string path_;
  int fd_ = -1;
};

// Joins shard outputs (file name, parsed JSON) into the unsharded result.
// Refuses (SweepError) non-shard documents, mismatched fingerprints, counts
// or headers, overlapping and missing points.
std::pair<Result, ResultMeta> merge_shards(const std::vector<std::pair<std::string, nlohmann::json>>& docs);

// "point 3 (alpha 15 deg, h/b 0.1, flaps 10/-5 deg)"
std::string describe_point(const PointResult& p);
// The warnings of one point (empty: none), each starting with
// describe_point: a relaxed wake that did not converge (a flat wake is not
// iterated, so never), rcond below kRcondWarnBelow (0 = not estimated: none).
std::vector<std::string> point_warnings(const PointResult& p, const WakeOptions& wake);
// The same, and for a point of the 1990 wake iteration (model without
// wake_traced_node_to_node) the unconverged-wake warning says that this is
// that iteration's behaviour (QUIRKS.md Q3) and what the reference gives.
std::vector<std::string> point_warnings(const PointResult& p, const WakeOptions& wake, const Model& model);

// Warnings about the case as a whole, before any point is computed: every
// nonzero angle below 1 deg (radians given for degrees?).
// Flaps whose hinge cuts panels mid-chord on the listing's lattice (only
// with model.flaps_in_lattice = false, the legacy variant): the increments
// then jump under refinement (QUIRKS.md Q27). Part of case_warnings; also
// printed by `vlmfig converge` for each of its lattices.
std::vector<std::string> hinge_cut_warnings(const Case& c);
std::vector<std::string> case_warnings(const Case& c);

// "12/40 points (30%), 2.5 points/s, 0:00:11 left" (no rate before the
// first point).
std::string format_progress(std::size_t done, std::size_t total, std::size_t done_this_run, double elapsed_s);

}  // namespace vlmfig::io
