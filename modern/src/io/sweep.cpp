// io/sweep.cpp
#include "vlmfig/io/sweep.hpp"

#include "vlmfig/io/files.hpp"
#include "vlmfig/lattice.hpp"
#include "vlmfig/planform.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <sstream>

namespace vlmfig::io {

std::string case_fingerprint(std::string_view case_bytes, Variant variant, std::string_view solver,
                             std::string_view program_version) {
  // Fields separated by a NUL so that no two inputs collide by concatenation.
  std::string all;
  for (std::string_view f : {case_bytes, to_string(variant), solver, program_version}) {
    all += f;
    all += '\0';
  }
  return record_checksum(all);
}

ShardSpec parse_shard(std::string_view text) {
  const std::string rule = "--shard = '" + std::string(text) + "': must be K/N with integers 1 <= K <= N";
  const auto slash = text.find('/');
  if (slash == std::string_view::npos) throw SweepError(rule);
  ShardSpec s;
  const std::string_view k = text.substr(0, slash), n = text.substr(slash + 1);
  const auto rk = std::from_chars(k.data(), k.data() + k.size(), s.index);
  const auto rn = std::from_chars(n.data(), n.data() + n.size(), s.count);
  if (k.empty() || n.empty() || rk.ec != std::errc() || rk.ptr != k.data() + k.size() || rn.ec != std::errc() ||
      rn.ptr != n.data() + n.size() || s.count < 1 || s.index < 1 || s.index > s.count)
    throw SweepError(rule);
  return s;
}

std::size_t shard_size(std::size_t total_points, const ShardSpec& s) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < total_points; ++i) n += in_shard(i, s) ? 1 : 0;
  return n;
}

namespace {
nlohmann::json shard_json(const std::optional<ShardInfo>& s) {
  if (!s) return nullptr;
  return {{"index", s->index}, {"count", s->count}, {"total_points", s->total_points}};
}
}  // namespace

std::string journal_header_line(const JournalHeader& h) {
  nlohmann::json j;
  j["journal"] = kJournalSchema;
  j["case_fingerprint"] = h.case_fingerprint;
  j["shard"] = shard_json(h.shard);
  j["total_points"] = h.total_points;
  return j.dump();
}

namespace {
// A point line: {"checksum":"fnv1a64:<16 hex>","point":<point_to_json>};
// the checksum is of the point's text exactly as written, found at a fixed
// offset, so no re-serialisation takes part in the check.
constexpr std::string_view kLineHead = "{\"checksum\":\"";
constexpr std::size_t kChecksumSize = 24;  // "fnv1a64:" + 16 hex digits
constexpr std::string_view kLineMid = "\",\"point\":";
}  // namespace

std::string journal_point_line(const PointResult& p) {
  const nlohmann::json j = point_to_json(p);
  require_finite(j, "result.points[index " + std::to_string(p.index) + "]");
  const std::string text = j.dump();
  return std::string(kLineHead) + record_checksum(text) + std::string(kLineMid) + text + "}";
}

PointResult parse_journal_point_line(const std::string& line) {
  const std::size_t body = kLineHead.size() + kChecksumSize + kLineMid.size();
  if (line.size() < body + 2 || line.compare(0, kLineHead.size(), kLineHead) != 0 ||
      line.compare(kLineHead.size() + kChecksumSize, kLineMid.size(), kLineMid) != 0 || line.back() != '}')
    throw std::runtime_error("not a {\"checksum\", \"point\"} record");
  const std::string text = line.substr(body, line.size() - body - 1);
  const std::string sum = line.substr(kLineHead.size(), kChecksumSize);
  if (record_checksum(text) != sum)
    throw std::runtime_error("checksum mismatch: the record was changed after it was written (" + sum +
                             " recorded, " + record_checksum(text) + " now)");
  return point_from_json(nlohmann::json::parse(text));
}

std::string operating_point_mismatch(const PointResult& p, const OperatingPoint& expected) {
  const OperatingPoint& a = p.point;
  std::ostringstream os;
  os.precision(17);
  auto h = [](const std::optional<double>& v) { return v ? std::to_string(*v) : std::string("free air"); };
  if (a.alpha_deg != expected.alpha_deg)
    os << "alpha " << a.alpha_deg << " deg, the sweep has " << expected.alpha_deg << " deg";
  else if (a.height_over_span.has_value() != expected.height_over_span.has_value() ||
           (a.height_over_span && *a.height_over_span != *expected.height_over_span))
    os << "h/b " << h(a.height_over_span) << ", the sweep has " << h(expected.height_over_span);
  else if (a.flap_deflections_deg != expected.flap_deflections_deg)
    os << "other flap deflections than the sweep's";
  return os.str();
}

Journal parse_journal(const std::string& text, const std::string& source) {
  Journal jr;
  std::vector<std::string> lines;
  std::size_t start = 0;
  bool tail_incomplete = false;
  while (start < text.size()) {
    const auto nl = text.find('\n', start);
    if (nl == std::string::npos) {
      lines.push_back(text.substr(start));
      tail_incomplete = true;
      break;
    }
    lines.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  if (tail_incomplete) {  // killed while writing its last line
    lines.pop_back();
    jr.dropped_incomplete_tail = true;
  }
  if (lines.empty()) throw SweepError(source + ": empty journal (no header line); delete it to start afresh");
  nlohmann::json h;
  try {
    h = nlohmann::json::parse(lines[0]);
  } catch (const std::exception&) {
    throw SweepError(source + ": line 1 is not a " + kJournalSchema + " header; delete the file to start afresh");
  }
  if (!h.is_object() || h.value("journal", "") != kJournalSchema || !h.contains("case_fingerprint") ||
      !h.at("case_fingerprint").is_string() || !h.contains("total_points") ||
      !h.at("total_points").is_number_unsigned())
    throw SweepError(source + ": line 1 is not a " + kJournalSchema + " header; delete the file to start afresh");
  jr.header.case_fingerprint = h.at("case_fingerprint").get<std::string>();
  jr.header.total_points = h.at("total_points").get<std::size_t>();
  if (h.contains("shard") && !h.at("shard").is_null()) {
    nlohmann::json wrap = {{"shard", h.at("shard")}};
    try {
      jr.header.shard = meta_from_json(wrap).shard;
    } catch (const std::exception& e) {
      throw SweepError(source + ": line 1: " + e.what());
    }
  }
  for (std::size_t i = 1; i < lines.size(); ++i) {
    try {
      jr.points.push_back(parse_journal_point_line(lines[i]));
    } catch (const std::exception& e) {
      throw SweepError(source + ": line " + std::to_string(i + 1) + " is damaged (" + e.what() +
                       "); delete the file to start afresh");
    }
  }
  return jr;
}

JournalWriter::JournalWriter(std::string path, const std::string& initial) : path_(std::move(path)) {
  TemporaryFile t;
  try {
    t = create_temporary(path_, ".new", 0644);  // exclusive: never through a planted file or link
  } catch (const std::exception& e) {
    throw SweepError("cannot write the journal " + path_ + " (" + e.what() + ")");
  }
  const std::string tmp = t.path;
  fd_ = t.fd;
  auto fail = [&](const std::string& what) {
    const std::string msg = "cannot write the journal " + path_ + " (" + what + ": " + std::strerror(errno) + ")";
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
    ::unlink(tmp.c_str());
    throw SweepError(msg);
  };
  // The lock (held until the descriptor closes, through the rename) tells
  // a second run on the same output that this one is writing it.
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) fail("lock");
  if (!write_all(fd_, initial)) fail("write");
  if (::fsync(fd_) != 0) fail("fsync");
  if (::rename(tmp.c_str(), path_.c_str()) != 0) fail("rename");
}

bool journal_in_use(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
  if (fd < 0) return false;
  const bool busy = ::flock(fd, LOCK_EX | LOCK_NB) != 0 && errno == EWOULDBLOCK;
  ::close(fd);  // releases the lock taken here, if any
  return busy;
}

JournalWriter::~JournalWriter() {
  if (fd_ >= 0) ::close(fd_);
}

void JournalWriter::append(const std::string& line) {
  if (fd_ < 0) throw SweepError("journal " + path_ + " is closed");
  if (!write_all(fd_, line + "\n"))
    throw SweepError("writing the journal " + path_ + " failed (" + std::strerror(errno) + ")");
  if (::fdatasync(fd_) != 0)
    throw SweepError("syncing the journal " + path_ + " failed (" + std::strerror(errno) + ")");
}

void JournalWriter::remove() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  ::unlink(path_.c_str());
}

std::pair<Result, ResultMeta> merge_shards(const std::vector<std::pair<std::string, nlohmann::json>>& docs) {
  if (docs.empty()) throw SweepError("nothing to merge (give the shard outputs)");
  std::optional<ShardInfo> first;
  std::string fingerprint;
  nlohmann::json header;  // everything but points and shard: identical in every shard
  std::map<std::size_t, std::pair<PointResult, std::string>> points;  // index -> point, file
  std::map<int, std::string> seen_shards;
  Result base;
  for (const auto& [name, doc] : docs) {
    ResultMeta meta;
    Result r;
    try {
      r = result_from_json(doc);
      meta = meta_from_json(doc);
    } catch (const std::exception& e) {
      throw SweepError(name + ": " + e.what());
    }
    if (!meta.shard)
      throw SweepError(name + ": not a shard output (no \"shard\" field; write it with vlmfig run --shard K/N)");
    if (meta.case_fingerprint.empty()) throw SweepError(name + ": no case_fingerprint");
    // Each shard's points are protected by their checksum (to_json): an
    // edited value, a moved or added point is refused.
    if (!doc.contains("points_checksum") || !doc.at("points_checksum").is_string())
      throw SweepError(name + ": no points_checksum (not written by this vlmfig run --shard)");
    const std::string sum = record_checksum(doc.at("points").dump());
    if (doc.at("points_checksum").get<std::string>() != sum)
      throw SweepError(name + ": points_checksum " + doc.at("points_checksum").get<std::string>() +
                       " does not match its points (" + sum +
                       "): the file was changed after vlmfig wrote it; compute the shard again");
    nlohmann::json h = doc;
    h.erase("points");
    h.erase("shard");
    h.erase("points_checksum");
    if (!first) {
      first = meta.shard;
      fingerprint = meta.case_fingerprint;
      header = h;
      base = r;
    } else {
      if (meta.case_fingerprint != fingerprint)
        throw SweepError(name + ": case fingerprint " + meta.case_fingerprint + " differs from " + docs[0].first +
                         " (" + fingerprint +
                         "): the shards come from different cases, variants, solvers or program versions");
      if (meta.shard->count != first->count || meta.shard->total_points != first->total_points)
        throw SweepError(name + ": shard " + std::to_string(meta.shard->index) + "/" +
                         std::to_string(meta.shard->count) + " of " + std::to_string(meta.shard->total_points) +
                         " points does not match " + docs[0].first + " (shard " + std::to_string(first->index) + "/" +
                         std::to_string(first->count) + " of " + std::to_string(first->total_points) + " points)");
      if (h != header)
        throw SweepError(name + ": header fields (geometry, reference, ...) differ from " + docs[0].first);
    }
    const auto [it, fresh] = seen_shards.emplace(meta.shard->index, name);
    if (!fresh)
      throw SweepError(name + ": shard " + std::to_string(meta.shard->index) + "/" + std::to_string(meta.shard->count) +
                       " given twice (also " + it->second + ")");
    for (PointResult& p : r.points) {
      if (p.index >= meta.shard->total_points)
        throw SweepError(name + ": point index " + std::to_string(p.index) + " is beyond the sweep's " +
                         std::to_string(meta.shard->total_points) + " points");
      const std::size_t idx = p.index;
      const auto [pit, pfresh] = points.emplace(idx, std::make_pair(std::move(p), name));
      if (!pfresh)
        throw SweepError(name + ": point " + std::to_string(idx) + " overlaps with " + pit->second.second +
                         " (each point must come from exactly one shard)");
    }
  }
  // Every index is below total_points and unique, so the points are
  // complete exactly when there are total_points of them; the first
  // missing indices are found in the gaps of the sorted map (no loop, and
  // no allocation, over a total_points that a file may set to 1e12).
  if (points.size() != first->total_points) {
    std::ostringstream os;
    os << first->total_points - points.size() << " of " << first->total_points << " points missing (indices";
    std::size_t listed = 0, next = 0;
    auto it = points.begin();
    while (listed < 10 && next < first->total_points) {
      if (it != points.end() && it->first == next) {
        ++it;
      } else {
        os << " " << next;
        ++listed;
      }
      ++next;
    }
    if (first->total_points - points.size() > listed) os << " ...";
    os << "); missing shards:";
    listed = 0;
    for (int k = 1; k <= first->count && listed <= 10; ++k)
      if (!seen_shards.count(k)) os << (++listed > 10 ? " ..." : " " + std::to_string(k) + "/" + std::to_string(first->count));
    throw SweepError(os.str());
  }
  base.points.clear();
  for (auto& [idx, pp] : points) base.points.push_back(std::move(pp.first));
  ResultMeta meta;
  meta.case_fingerprint = fingerprint;
  meta.title = header.contains("title") && header.at("title").is_string() ? header.at("title").get<std::string>() : "";
  if (header.contains("model") && header.at("model").is_object()) meta.model = header.at("model");
  return {base, meta};
}

// "point 3 (alpha 15 deg, h/b 0.1, flaps 10/-5 deg)"
std::string describe_point(const PointResult& p) {
  std::ostringstream os;
  os << "point " << p.index << " (alpha " << p.point.alpha_deg << " deg, h/b ";
  if (p.point.height_over_span)
    os << *p.point.height_over_span;
  else
    os << "free air";
  os << ", flaps ";
  if (p.point.flap_deflections_deg.empty()) os << "none";
  for (std::size_t f = 0; f < p.point.flap_deflections_deg.size(); ++f)
    os << (f ? "/" : "") << p.point.flap_deflections_deg[f];
  if (!p.point.flap_deflections_deg.empty()) os << " deg";
  os << ")";
  return os.str();
}

std::vector<std::string> point_warnings(const PointResult& p, const WakeOptions& wake) {
  std::vector<std::string> w;
  if (p.wake.model == WakeModel::relaxed && !p.wake.converged) {
    std::ostringstream os;
    os << describe_point(p) << ": relaxed wake not converged in " << p.wake.iterations
       << " iterations (stopped at wake.max_iterations = " << wake.max_iterations.value_or(p.wake.iterations)
       << " before passing the convergence test; residual " << p.wake.residual_deg << " deg, tolerance "
       << wake.tolerance_deg << " deg)";
    if (p.wake.ground_safeguard_nodes > 0)
      os << "; " << p.wake.ground_safeguard_nodes << " wake node moves were held by the ground safeguard: the "
         << "traced step (wake.node_spacing" << (wake.node_spacing ? " = " + format_number(*wake.node_spacing) : "")
         << ") is longer than the trailing edge's height above the ground allows; a spacing of at most half the "
            "lowest trailing-edge height converges (the reference's own spacing when wake.node_spacing is not given)";
    w.push_back(os.str());
  }
  if (p.rcond > 0.0 && p.rcond < kRcondWarnBelow) {
    std::ostringstream os;
    os << describe_point(p) << ": influence matrix ill-conditioned (rcond " << p.rcond << " < " << kRcondWarnBelow
       << "; fewer than 5 significant digits guaranteed)";
    w.push_back(os.str());
  }
  return w;
}

std::vector<std::string> point_warnings(const PointResult& p, const WakeOptions& wake, const Model& model) {
  std::vector<std::string> w = point_warnings(p, wake);
  // The 1990 wake iteration (QUIRKS.md Q3, Q11, Q14) moves every node one
  // step from its flat position and measures the angle against that flat
  // node, so its residual need not fall: say so, and what the reference does.
  if (!w.empty() && p.wake.model == WakeModel::relaxed && !p.wake.converged && !model.wake_traced_node_to_node)
    w.front() += "; this is the 1990 wake iteration's behaviour (legacy wake move, legacy_fortran/QUIRKS.md Q3 and "
                 "Q14: each node is moved one step from its flat position, so the residual need not fall); the "
                 "reference variant traces the wake node to node and converges to wake.tolerance_deg "
                 "(--variant reference)";
  return w;
}

std::vector<std::string> hinge_cut_warnings(const Case& c) {
  std::vector<std::string> w;
  // The listing's per-point flap scheme (Model::flaps_in_lattice false,
  // QUIRKS.md Q27) deflects a panel by where its points fall: a hinge that
  // cuts panels mid-chord moves the increment as the lattice moves across it.
  // Counted on the undeflected lattice (build_lattice): strip i's panel k
  // spans chord fractions [v - (c - v)/2, v + 3 (c - v)/2] from its vortex
  // (v, quarter panel) and control point (c, three-quarter panel).
  if (c.method == Method::vortex_lattice && !c.model.flaps_in_lattice && !c.flaps.empty()) {
    try {
      const PlanformGeometry g = make_planform(c.planform, c.model);
      const LatticeOptions opt = effective_lattice(c);
      const Lattice lat = build_lattice(g, opt);
      const std::vector<FlapInput> fl = flap_inputs(c, {});
      for (std::size_t f = 0; f < fl.size(); ++f) {
        int covered = 0, cut = 0;
        for (int i = 0; i < lat.nspan; ++i) {
          const double y = lat.strip_y[static_cast<std::size_t>(i)];
          const double chord = lat.strip_chord[static_cast<std::size_t>(i)];
          if (!(y > fl[f].y1 && y < fl[f].y2) || !(chord > 0.0)) continue;
          ++covered;
          const double xh = fl[f].x1 + (y - fl[f].y1) * (fl[f].x2 - fl[f].x1) / (fl[f].y2 - fl[f].y1);
          const double fh = (xh - g.x_leading_edge(y)) / chord;
          const auto v = lat.vortex_fractions(i), cp = lat.control_fractions(i);
          for (int k = 0; k < lat.nchord; ++k) {
            const double d = 2.0 * (cp[static_cast<std::size_t>(k)] - v[static_cast<std::size_t>(k)]);
            const double a = v[static_cast<std::size_t>(k)] - 0.25 * d;
            // 1e-9 of the chord: the fractions' round-off is ~1e-15.
            if (fh > a + 1e-9 && fh < a + d - 1e-9) ++cut;
          }
        }
        if (cut > 0) {
          std::ostringstream os;
          os << "flaps[" << f << "]: its hinge cuts " << cut << " of the " << covered << " strips it spans mid-panel on "
             << "the " << opt.chordwise << " x " << opt.spanwise << " lattice; with the listing's per-point flap "
             << "scheme (model.flaps_in_lattice = false, legacy_fortran/QUIRKS.md Q27) such a panel is deflected by "
             << "where its points fall, so the flap increments jump as the lattice moves across the hinge; the "
             << "reference variant builds the lattice around the flap";
          w.push_back(os.str());
        }
      }
    } catch (const std::exception&) {
      // A planform the lattice cannot be built on is refused by the
      // analysis with its own message.
    }
  }
  return w;
}

std::vector<std::string> case_warnings(const Case& c) {
  std::vector<std::string> w;
  // Angles are degrees. A case whose every nonzero angle (alpha and flap
  // deflections) is below 1 deg in magnitude looks like one written in
  // radians (0.1..0.4 rad = 6..23 deg).
  std::vector<std::string> listed;
  bool any_nonzero = false, all_small = true;
  auto look = [&](const std::string& key, const std::vector<double>& v) {
    bool here = false;
    for (double a : v) {
      if (a == 0.0) continue;
      any_nonzero = here = true;
      all_small = all_small && std::fabs(a) < 1.0;
    }
    if (here) {
      std::ostringstream os;
      os << key << " = [";
      for (std::size_t i = 0; i < v.size() && i < 6; ++i) os << (i ? ", " : "") << v[i];
      os << (v.size() > 6 ? ", ...]" : "]");
      listed.push_back(os.str());
    }
  };
  look("flight.alpha_deg", c.flight.alpha_deg);
  for (std::size_t f = 0; f < c.flaps.size(); ++f)
    look("flaps[" + std::to_string(f) + "].deflection_deg", c.flaps[f].deflection_deg);
  if (any_nonzero && all_small) {
    std::string text;
    for (const auto& l : listed) text += (text.empty() ? "" : ", ") + l;
    w.push_back("every angle of the case is below 1 deg (" + text +
                "): angles are in degrees; were they given in radians?");
  }
  // A reference lattice coarser than the measured default (case.hpp
  // effective_lattice; docs/converge.md "The reference's default lattice").
  if (c.method == Method::vortex_lattice && c.model.variant == Variant::reference) {
    const LatticeOptions l = effective_lattice(c);
    if (l.chordwise < kReferenceLatticeChordwise || l.spanwise < kReferenceLatticeSpanwise) {
      std::ostringstream os;
      os << "lattice.chordwise x lattice.spanwise = " << l.chordwise << " x " << l.spanwise
         << " is coarser than the reference's measured default " << kReferenceLatticeChordwise << " x "
         << kReferenceLatticeSpanwise
         << " (docs/converge.md): on the examples' wings 12 x 12 cosine is up to 0.7 % off the converged CL and 3 % "
            "off the converged flap derivatives; `vlmfig converge CASE --lattices 6x6,12x12,24x24,48x48` measures "
            "this case";
      w.push_back(os.str());
    }
  }
  for (auto& h : hinge_cut_warnings(c)) w.push_back(std::move(h));
  return w;
}

std::string format_progress(std::size_t done, std::size_t total, std::size_t done_this_run, double elapsed_s) {
  std::ostringstream os;
  const int pct = total ? static_cast<int>(100.0 * static_cast<double>(done) / static_cast<double>(total)) : 100;
  os << done << "/" << total << " points (" << pct << "%)";
  if (done_this_run > 0 && elapsed_s > 0.0) {
    const double rate = static_cast<double>(done_this_run) / elapsed_s;
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.3g", rate);
    os << ", " << buf << " points/s";
    const double left = static_cast<double>(total - std::min(done, total)) / rate;
    const long s = std::lround(left);
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
    os << ", " << buf << " left";
  }
  return os.str();
}

}  // namespace vlmfig::io
