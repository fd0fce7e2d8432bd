// influence.cpp - see influence.hpp.
#include "vlmfig/influence.hpp"
#include "vlmfig/treecode.hpp"

#include "huge_pages.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

// Rows (control points, station points) are independent: parallel when
// OpenMP is available, identical results either way.
// Loops with less work than kParallelWork segment evaluations run on one
// thread (the fork/join costs more than it saves; results are identical).
#ifdef _OPENMP
#define VLMFIG_PRAGMA(x) _Pragma(#x)
#define VLMFIG_PARALLEL_FOR(work) VLMFIG_PRAGMA(omp parallel for schedule(dynamic) if ((work) > kParallelWork))
#else
#define VLMFIG_PARALLEL_FOR(work)
#endif

namespace vlmfig {

namespace {

constexpr double kParallelWork = 2.0e5;
// The scalar (legacy) loops use the same threshold in segment calls: on the
// listed 1990 case two threads were measured slower than one (the work per
// fork is a few hundred microseconds).
// Cache blocking of the fast path: points per tile, segments per chunk
// (2048 segments x 7 doubles = 112 KiB, inside a 1 MiB L2 with the points).
constexpr std::size_t kPointTile = 32;
constexpr std::size_t kSegmentChunk = 2048;

// One straight piece of a strip's trailing line on the wing, in left-leg
// orientation (from its downstream end A = QX to its upstream end B = QU,
// as BIOTVEC builds the left legs; a right leg is the same piece reversed,
// velocity negated), carrying sum_{K<=m} Gamma(K, i). The line runs
// through the bound-vortex ends left/right(0..nc-1, i) to the TE point; on
// a fitted lattice it also bends through the leading corners of a panel
// whose leading edge is a hinge line (Lattice::knee), so that each piece
// lies on one facet of the deflected surface. Without knees piece m is the
// listing's leg m.
struct LegPiece {
  Segment seg;
  std::size_t m;
};

// The pieces of a strip's two lines summed per m in line order (one piece
// per m without knees: assigned, so the listing's sums are unchanged);
// value(j, left) is piece j's contribution.
template <class T, class Value>
void bin_pieces(const std::vector<LegPiece>& pieces, std::vector<T>& bin_l, std::vector<T>& bin_r, Value&& value) {
  std::size_t last = bin_l.size();
  for (std::size_t j = 0; j < pieces.size(); ++j) {
    const T vl = value(j, true), vr = value(j, false);
    const std::size_t mm = pieces[j].m;
    if (mm != last) {
      bin_l[mm] = vl;
      bin_r[mm] = vr;
    } else {
      bin_l[mm] += vl;
      bin_r[mm] += vr;
    }
    last = mm;
  }
}

std::vector<LegPiece> wing_line(const Lattice& lat, int i, bool left) {
  const std::size_t ii = static_cast<std::size_t>(i);
  std::vector<Vec3> nodes;
  std::vector<std::size_t> carry;  // m of the piece that starts at the node
  for (int k = 0; k < lat.nchord; ++k) {
    const std::size_t id = lat.index(k, i);
    if (k > 0 && !lat.knee.empty() && lat.knee[id]) {
      nodes.push_back(left ? lat.corner_left[id] : lat.corner_right[id]);
      carry.push_back(static_cast<std::size_t>(k - 1));
    }
    nodes.push_back(left ? lat.left[id] : lat.right[id]);
    carry.push_back(static_cast<std::size_t>(k));
  }
  nodes.push_back(left ? lat.te_left[ii] : lat.te_right[ii]);
  std::vector<LegPiece> out;
  for (std::size_t j = 0; j + 1 < nodes.size(); ++j) out.push_back({{nodes[j + 1], nodes[j]}, carry[j]});
  return out;
}

// Semi-infinite closure after `last`, left-leg orientation (from infinity to
// `last`), with images.
Vec3 closure_velocity(Vec3 last, const WakeClosure& c, Vec3 p, const ImageSet& images, KernelCutoffs cut) {
  Vec3 v = -semi_infinite_velocity(last, c.direction, p, cut);
  // Left mirror: reflection reverses the orientation.
  const Vec3 ml{last.x, -last.y, last.z};
  const Vec3 md{c.direction.x, -c.direction.y, c.direction.z};
  if (images.left_mirror) v += semi_infinite_velocity(ml, md, p, cut);
  if (images.ground) {
    auto map_dir = [&](Vec3 s, Vec3 d) {
      const Vec3 a = ground_map(s, *images.ground);
      const Vec3 b = ground_map(s + d, *images.ground);
      const Vec3 e = b - a;
      const double n = std::sqrt(dot(e, e));
      return Vec3{e.x / n, e.y / n, e.z / n};
    };
    v += semi_infinite_velocity(ground_map(last, *images.ground), map_dir(last, c.direction), p, cut);
    if (images.left_mirror) v -= semi_infinite_velocity(ground_map(ml, *images.ground), map_dir(ml, md), p, cut);
  }
  return v;
}

// Velocity at p of the whole wake part of one line (TE -> nodes), unit
// circulation, left-leg orientation.
Vec3 wake_line_velocity(const WakeLine& line, Vec3 p, const ImageSet& images, const WakeClosure& closure,
                        KernelCutoffs cut) {
  Vec3 v{};
  Vec3 up = line.te;
  for (const Vec3& down : line.nodes) {
    v += imaged_segment_velocity({down, up}, p, images, cut);
    up = down;
  }
  if (closure.enabled) v += closure_velocity(line.nodes.back(), closure, p, images, cut);
  return v;
}

// Adds to v the velocity at p of every trailing leg of all strips (on-wing
// part and wake), strip by strip as BIOTVEC orders them: on-wing segment m of
// strip i carries sum_{K<=m} Gamma(K, i), the wake part sum_K Gamma(K, i).
// Accumulates into v in that order (the legacy variant's round-off).
template <class Gamma>
void add_legs_velocity(Vec3& v, const std::vector<std::vector<LegPiece>>& lines_l,
                       const std::vector<std::vector<LegPiece>>& lines_r, const Wake& wake, int ns,
                       const Gamma& g, Vec3 p, const ImageSet& images, const WakeClosure& closure) {
  for (int i = 0; i < ns; ++i) {
    const auto& ll = lines_l[static_cast<std::size_t>(i)];
    const auto& lr = lines_r[static_cast<std::size_t>(i)];
    double cum = 0.0;
    std::size_t done = 0;  // cum holds sum_{K < done}
    for (std::size_t j = 0; j < ll.size(); ++j) {
      for (; done <= ll[j].m; ++done) cum += g(static_cast<int>(done), i);
      v += cum * imaged_segment_velocity(ll[j].seg, p, images, kWakeCutoffs);
      v -= cum * imaged_segment_velocity(lr[j].seg, p, images, kWakeCutoffs);
    }
    const std::size_t ii = static_cast<std::size_t>(i);
    v += cum * wake_line_velocity(wake.left[ii], p, images, closure, kWakeCutoffs);
    v -= cum * wake_line_velocity(wake.right[ii], p, images, closure, kWakeCutoffs);
  }
}

Vec3 normal(double d, double di) {
  return {std::cos(di) * std::sin(d), std::sin(di) * std::cos(d), -std::cos(di) * std::cos(d)};
}

}  // namespace

InfluenceAssembler::InfluenceAssembler(const Lattice& lat, const ImageSet& images)
    : lat_(&lat), images_(images) {
  const std::size_t n = lat.size();
  const int nc = lat.nchord;
  wing_.assign(n * n, Vec3{});
  std::vector<std::vector<LegPiece>> lines_l, lines_r;
  for (int i = 0; i < lat.nspan; ++i) {
    lines_l.push_back(wing_line(lat, i, true));
    lines_r.push_back(wing_line(lat, i, false));
  }
  VLMFIG_PARALLEL_FOR(static_cast<double>(n) * (static_cast<double>(3 * lat.size() * images_.count())))
  for (std::size_t r = 0; r < n; ++r) {
    std::vector<Vec3> suffix_l(static_cast<std::size_t>(nc) + 1), suffix_r(static_cast<std::size_t>(nc) + 1);
    std::vector<Vec3> bin_l(static_cast<std::size_t>(nc)), bin_r(static_cast<std::size_t>(nc));
    const Vec3 p = lat.control[r];
    for (int i = 0; i < lat.nspan; ++i) {
      const auto& ll = lines_l[static_cast<std::size_t>(i)];
      const auto& lr = lines_r[static_cast<std::size_t>(i)];
      bin_pieces(ll, bin_l, bin_r, [&](std::size_t j, bool left) {
        return imaged_segment_velocity((left ? ll : lr)[j].seg, p, images_, kInfluenceCutoffs);
      });
      suffix_l[static_cast<std::size_t>(nc)] = {};
      suffix_r[static_cast<std::size_t>(nc)] = {};
      for (int m = nc - 1; m >= 0; --m) {
        const std::size_t mm = static_cast<std::size_t>(m);
        suffix_l[mm] = suffix_l[mm + 1] + bin_l[mm];
        suffix_r[mm] = suffix_r[mm + 1] + bin_r[mm];
      }
      for (int k = 0; k < nc; ++k) {
        const std::size_t c = lat.index(k, i);
        const Vec3 bound =
            imaged_segment_velocity({lat.left[c], lat.right[c]}, p, images_, kInfluenceCutoffs);
        const std::size_t kk = static_cast<std::size_t>(k);
        wing_[r + n * c] = bound + suffix_l[kk] - suffix_r[kk];
      }
    }
  }
}

Eigen::MatrixXd InfluenceAssembler::matrix(const Wake& wake, std::span<const double> deltd, double dihedral_rad,
                                           const WakeClosure& closure) const {
  const Lattice& lat = *lat_;
  const std::size_t n = lat.size();
  Eigen::MatrixXd a(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  VLMFIG_PARALLEL_FOR(static_cast<double>(n) * (static_cast<double>(lat.nspan) * static_cast<double>(wake.left.empty() ? 1 : wake.left[0].nodes.size()) * 2.0 * static_cast<double>(images_.count())))
  for (std::size_t r = 0; r < n; ++r) {
    std::vector<Vec3> wl(static_cast<std::size_t>(lat.nspan)), wr(static_cast<std::size_t>(lat.nspan));
    const Vec3 p = lat.control[r];
    for (int i = 0; i < lat.nspan; ++i) {
      const std::size_t ii = static_cast<std::size_t>(i);
      wl[ii] = wake_line_velocity(wake.left[ii], p, images_, closure, kInfluenceCutoffs);
      wr[ii] = wake_line_velocity(wake.right[ii], p, images_, closure, kInfluenceCutoffs);
    }
    const Vec3 nr = lat.normal.empty() ? normal(deltd[r], dihedral_rad) : lat.normal[r];
    for (std::size_t c = 0; c < n; ++c) {
      const std::size_t ii = c / static_cast<std::size_t>(lat.nchord);
      const Vec3 v = wing_[r + n * c] + wl[ii] - wr[ii];
      a(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = nr.x * v.x + nr.y * v.y + nr.z * v.z;
    }
  }
  return a;
}

Eigen::VectorXd right_hand_side(std::span<const double> slopes_rad, double alpha_rad, double dihedral_rad) {
  Eigen::VectorXd b(static_cast<Eigen::Index>(slopes_rad.size()));
  for (std::size_t i = 0; i < slopes_rad.size(); ++i)
    b(static_cast<Eigen::Index>(i)) = 1.0 * std::sin(alpha_rad - slopes_rad[i]) * std::cos(dihedral_rad);
  return b;
}

StationVelocities station_velocities(const Lattice& lat, const Wake& wake, const ImageSet& images,
                                     const Eigen::VectorXd& gamma, bool all_bound_vortices,
                                     const WakeClosure& closure) {
  const int ns = lat.nspan;
  const int nc = lat.nchord;
  const std::size_t nw = wake.left.empty() ? 0 : wake.left[0].nodes.size() - 1;  // NWAKE
  // Station points.
  std::vector<std::vector<Vec3>> pts(static_cast<std::size_t>(ns) + 1);
  for (int j = 0; j <= ns; ++j) {
    const WakeLine& line = j < ns ? wake.left[static_cast<std::size_t>(j)] : wake.right[static_cast<std::size_t>(ns - 1)];
    auto& v = pts[static_cast<std::size_t>(j)];
    v.push_back(line.te);
    for (std::size_t k = 0; k < nw; ++k) v.push_back(line.nodes[k]);
  }
  // Circulation carried by each leg segment: on-wing segment m of strip i
  // carries sum_{K<=m} Gamma(K,i); the wake part carries sum_K Gamma(K,i).
  auto g = [&](int k, int i) { return gamma(static_cast<Eigen::Index>(lat.index(k, i))); };
  std::vector<std::vector<LegPiece>> lines_l, lines_r;
  for (int i = 0; i < ns; ++i) {
    lines_l.push_back(wing_line(lat, i, true));
    lines_r.push_back(wing_line(lat, i, false));
  }
  StationVelocities out(pts.size());
  std::vector<std::pair<std::size_t, std::size_t>> flat;
  for (std::size_t j = 0; j < pts.size(); ++j) {
    out[j].assign(pts[j].size(), Vec3{});
    for (std::size_t l = 0; l < pts[j].size(); ++l) flat.emplace_back(j, l);
  }
  VLMFIG_PARALLEL_FOR(static_cast<double>(flat.size()) * (static_cast<double>(3 * lat.size() * images.count())))
  for (std::size_t q = 0; q < flat.size(); ++q) {
    {
      const std::size_t j = flat[q].first, l = flat[q].second;
      const Vec3 p = pts[j][l];
      Vec3 v{};
      // Bound vortices.
      for (int i = 0; i < ns; ++i)
        for (int k = 0; k < nc; ++k) {
          if (!all_bound_vortices && !(i == ns - 1 && k == nc - 1)) continue;
          const std::size_t c = lat.index(k, i);
          v += g(k, i) * imaged_segment_velocity({lat.left[c], lat.right[c]}, p, images, kWakeCutoffs);
        }
      // Legs.
      add_legs_velocity(v, lines_l, lines_r, wake, ns, g, p, images, closure);
      out[j][l] = v;
    }
  }
  return out;
}

std::vector<Vec3> induced_velocities(const Lattice& lat, const Wake& wake, const ImageSet& images,
                                     const Eigen::VectorXd& gamma, const WakeClosure& closure,
                                     std::span<const Vec3> points, std::span<const int> exclude_strip) {
  const int ns = lat.nspan;
  const int nc = lat.nchord;
  auto g = [&](int k, int i) { return gamma(static_cast<Eigen::Index>(lat.index(k, i))); };
  std::vector<std::vector<LegPiece>> lines_l, lines_r;
  for (int i = 0; i < ns; ++i) {
    lines_l.push_back(wing_line(lat, i, true));
    lines_r.push_back(wing_line(lat, i, false));
  }
  std::vector<Vec3> out(points.size());
  VLMFIG_PARALLEL_FOR(static_cast<double>(points.size()) * (static_cast<double>(3 * lat.size() * images.count())))
  for (std::size_t q = 0; q < points.size(); ++q) {
    const Vec3 p = points[q];
    const int skip = q < exclude_strip.size() ? exclude_strip[q] : -1;
    Vec3 v{};
    for (int i = 0; i < ns; ++i) {
      if (i == skip) continue;
      for (int k = 0; k < nc; ++k) {
        const std::size_t c = lat.index(k, i);
        v += g(k, i) * imaged_segment_velocity({lat.left[c], lat.right[c]}, p, images, kWakeCutoffs);
      }
    }
    add_legs_velocity(v, lines_l, lines_r, wake, ns, g, p, images, closure);
    out[q] = v;
  }
  return out;
}

// ---- Reference fast path ---------------------------------------------------

namespace {

void push_imaged(SegmentBatch& b, const Segment& s, double g, const ImageSet& images) {
  const auto segs = images_of(s, images);
  for (std::size_t i = 0; i < images.count(); ++i) b.push(segs[i], g);
}

// Closure of a line ending at `last`, left-leg orientation, with images, as
// (start, direction, sign) triples (closure_velocity above).
template <class F>
void for_each_closure(Vec3 last, const WakeClosure& c, const ImageSet& images, F&& f) {
  f(last, c.direction, -1.0);
  const Vec3 ml{last.x, -last.y, last.z};
  const Vec3 md{c.direction.x, -c.direction.y, c.direction.z};
  if (images.left_mirror) f(ml, md, 1.0);
  if (images.ground) {
    auto map_dir = [&](Vec3 s, Vec3 d) {
      const Vec3 a = ground_map(s, *images.ground);
      const Vec3 b = ground_map(s + d, *images.ground);
      const Vec3 e = b - a;
      const double n = std::sqrt(dot(e, e));
      return Vec3{e.x / n, e.y / n, e.z / n};
    };
    f(ground_map(last, *images.ground), map_dir(last, c.direction), 1.0);
    if (images.left_mirror) f(ground_map(ml, *images.ground), map_dir(ml, md), -1.0);
  }
}

bool same_points(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y || a[i].z != b[i].z) return false;
  return true;
}

bool same_pieces(const std::vector<LegPiece>& a, const std::vector<LegPiece>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Segment& s = a[i].seg;
    const Segment& t = b[i].seg;
    if (a[i].m != b[i].m || s.a.x != t.a.x || s.a.y != t.a.y || s.a.z != t.a.z || s.b.x != t.b.x ||
        s.b.y != t.b.y || s.b.z != t.b.z)
      return false;
  }
  return true;
}

bool same_wake_line(const WakeLine& a, const WakeLine& b) {
  return a.te.x == b.te.x && a.te.y == b.te.y && a.te.z == b.te.z && same_points(a.nodes, b.nodes);
}

// Distinct trailing lines: line u has its wing polyline, wake line, and the
// strips (with sign +1 left line, -1 right line) whose legs it carries.
struct TrailingLine {
  const std::vector<LegPiece>* wing = nullptr;
  const WakeLine* wake = nullptr;
  std::vector<std::pair<int, double>> carriers;
};

std::vector<TrailingLine> trailing_lines(const std::vector<std::vector<LegPiece>>& lines_l,
                                         const std::vector<std::vector<LegPiece>>& lines_r, const Wake& wake) {
  const std::size_t ns = lines_l.size();
  std::vector<TrailingLine> out;
  for (std::size_t i = 0; i < ns; ++i) out.push_back({&lines_l[i], &wake.left[i], {{static_cast<int>(i), 1.0}}});
  for (std::size_t i = 0; i < ns; ++i) {
    if (i + 1 < ns && same_pieces(lines_r[i], lines_l[i + 1]) && same_wake_line(wake.right[i], wake.left[i + 1])) {
      out[i + 1].carriers.insert(out[i + 1].carriers.begin(), {static_cast<int>(i), -1.0});
    } else {
      out.push_back({&lines_r[i], &wake.right[i], {{static_cast<int>(i), -1.0}}});
    }
  }
  return out;
}

std::vector<std::vector<LegPiece>> wing_lines(const Lattice& lat, bool left) {
  std::vector<std::vector<LegPiece>> l;
  for (int i = 0; i < lat.nspan; ++i) l.push_back(wing_line(lat, i, left));
  return l;
}

}  // namespace

VortexSystem make_vortex_system(const Lattice& lat, const Wake& wake, const ImageSet& images,
                                const Eigen::VectorXd& gamma, bool all_bound_vortices, const WakeClosure& closure) {
  const int ns = lat.nspan, nc = lat.nchord;
  auto g = [&](int k, int i) { return gamma(static_cast<Eigen::Index>(lat.index(k, i))); };
  VortexSystem sys;
  for (int i = 0; i < ns; ++i) {
    sys.bound_begin.push_back(sys.segments.size());
    for (int k = 0; k < nc; ++k) {
      if (!all_bound_vortices && !(i == ns - 1 && k == nc - 1)) continue;
      const std::size_t c = lat.index(k, i);
      push_imaged(sys.segments, {lat.left[c], lat.right[c]}, g(k, i), images);
    }
  }
  sys.bound_begin.push_back(sys.segments.size());
  // cum[i][m] = sum_{K<=m} Gamma(K, i).
  std::vector<std::vector<double>> cum(static_cast<std::size_t>(ns), std::vector<double>(static_cast<std::size_t>(nc)));
  for (int i = 0; i < ns; ++i) {
    double c = 0.0;
    for (int m = 0; m < nc; ++m) cum[static_cast<std::size_t>(i)][static_cast<std::size_t>(m)] = c += g(m, i);
  }
  const auto lines_l = wing_lines(lat, true), lines_r = wing_lines(lat, false);
  for (const TrailingLine& t : trailing_lines(lines_l, lines_r, wake)) {
    auto strength = [&](std::size_t m) {
      double s = 0.0;
      for (const auto& [i, sign] : t.carriers) s += sign * cum[static_cast<std::size_t>(i)][m];
      return s;
    };
    for (const LegPiece& piece : *t.wing) push_imaged(sys.segments, piece.seg, strength(piece.m), images);
    const double total = strength(static_cast<std::size_t>(nc) - 1);
    Vec3 up = t.wake->te;
    for (const Vec3& down : t.wake->nodes) {
      push_imaged(sys.segments, {down, up}, total, images);
      up = down;
    }
    if (closure.enabled)
      for_each_closure(t.wake->nodes.back(), closure, images, [&](Vec3 st, Vec3 d, double sign) {
        sys.closure_start.push_back(st);
        sys.closure_dir.push_back(d);
        sys.closure_g.push_back(sign * total);
      });
  }
  return sys;
}

namespace {
// system_velocity at many points: above the treecode's threshold
// (use_treecode) by the treecode; else directly, segments in chunks of kSegmentChunk for a
// tile of kPointTile points (the chunk stays in cache; the per-point sum is
// the chunks' sums in order, the same for any thread count).
std::vector<Vec3> system_velocities(const VortexSystem& s, const std::vector<Vec3>& pts, KernelCutoffs cut,
                                    double core2) {
  const std::size_t np = pts.size(), ns = s.segments.size();
  if (use_treecode(np, ns, core2)) {
    // Segments by the treecode (treecode.hpp), closures directly.
    std::vector<Vec3> out = tree_velocities(s.segments, pts, cut);
    const std::size_t nc = s.closure_g.size();
    VLMFIG_PARALLEL_FOR(static_cast<double>(np) * static_cast<double>(nc))
    for (std::size_t q = 0; q < np; ++q)
      for (std::size_t j = 0; j < nc; ++j)
        out[q] += s.closure_g[j] * semi_infinite_velocity_cored(s.closure_start[j], s.closure_dir[j], pts[q], cut, core2);
    return out;
  }
  std::vector<Vec3> out(pts.size());
  const std::size_t ntiles = (np + kPointTile - 1) / kPointTile;
  VLMFIG_PARALLEL_FOR(static_cast<double>(np) * static_cast<double>(ns) / static_cast<double>(ntiles ? ntiles : 1))
  for (std::size_t t = 0; t < ntiles; ++t) {
    const std::size_t q1 = std::min(np, (t + 1) * kPointTile);
    for (std::size_t c = 0; c < ns; c += kSegmentChunk)
      for (std::size_t q = t * kPointTile; q < q1; ++q)
        out[q] += batch_velocity(s.segments, c, std::min(ns, c + kSegmentChunk), pts[q], cut, core2);
    for (std::size_t q = t * kPointTile; q < q1; ++q)
      for (std::size_t j = 0; j < s.closure_g.size(); ++j)
        out[q] += s.closure_g[j] * semi_infinite_velocity_cored(s.closure_start[j], s.closure_dir[j], pts[q], cut, core2);
  }
  return out;
}
}  // namespace

Vec3 system_velocity(const VortexSystem& s, Vec3 p, KernelCutoffs cut, double core2) {
  Vec3 v = batch_velocity(s.segments, 0, s.segments.size(), p, cut, core2);
  for (std::size_t j = 0; j < s.closure_g.size(); ++j)
    v += s.closure_g[j] * semi_infinite_velocity_cored(s.closure_start[j], s.closure_dir[j], p, cut, core2);
  return v;
}

FastInfluence::FastInfluence(const Lattice& lat, const ImageSet& images, std::span<const double> deltd,
                             double dihedral_rad, KernelCutoffs cut)
    : lat_(&lat), images_(images), deltd_(deltd.begin(), deltd.end()), cut_(cut) {
  const std::size_t n = lat.size();
  const int nc = lat.nchord, ns = lat.nspan;
  const std::size_t ni = images.count();
  for (std::size_t r = 0; r < n; ++r)
    normals_.push_back(lat.normal.empty() ? normal(deltd[r], dihedral_rad) : lat.normal[r]);
  // Strip i: [bound k][left pieces][right pieces], each with its images
  // (one piece per m without knees; Lattice::knee).
  SegmentBatch b;
  const auto lines_l = wing_lines(lat, true), lines_r = wing_lines(lat, false);
  std::vector<std::size_t> strip_begin;
  for (int i = 0; i < ns; ++i) {
    const std::size_t ii = static_cast<std::size_t>(i);
    strip_begin.push_back(b.size());
    for (int k = 0; k < nc; ++k) {
      const std::size_t c = lat.index(k, i);
      push_imaged(b, {lat.left[c], lat.right[c]}, 1.0, images);
    }
    for (const LegPiece& piece : lines_l[ii]) push_imaged(b, piece.seg, 1.0, images);
    for (const LegPiece& piece : lines_r[ii]) push_imaged(b, piece.seg, 1.0, images);
  }
  strip_begin.push_back(b.size());
  detail::resize_on_huge_pages(wing_, static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  const std::size_t ncs = static_cast<std::size_t>(nc);
  const std::size_t per_strip = (strip_begin.back() - strip_begin.front()) / static_cast<std::size_t>(ns);
  // Tiles of control points: a strip's segments stay in cache for a tile.
  const std::size_t ntiles = (n + kPointTile - 1) / kPointTile;
  VLMFIG_PARALLEL_FOR(static_cast<double>(n) * (static_cast<double>(per_strip) * static_cast<double>(ns)) / static_cast<double>(ntiles))
  for (std::size_t t = 0; t < ntiles; ++t) {
    // Normal components only (the matrix entry is n_r . v): n_r . v of each
    // segment from the kernel, then the image sums and the legs' suffix sums.
    std::vector<double> suf_l(ncs + 1, 0.0), suf_r(ncs + 1, 0.0), bin_l(ncs), bin_r(ncs), each;
    auto imaged = [&](std::size_t at) {
      double v = 0.0;
      for (std::size_t q = 0; q < ni; ++q) v += each[at + q];
      return v;
    };
    for (std::size_t i = 0; i < static_cast<std::size_t>(ns); ++i)
    for (std::size_t r = t * kPointTile; r < std::min(n, (t + 1) * kPointTile); ++r) {
      const Vec3 p = lat.control[r];
      const auto& pl = lines_l[i];
      const std::size_t np = pl.size();
      batch_each_normal(b, strip_begin[i], strip_begin[i + 1], p, normals_[r], cut_, each);
      bin_pieces(pl, bin_l, bin_r,
                 [&](std::size_t j, bool left) { return imaged((ncs + (left ? 0 : np) + j) * ni); });
      for (std::size_t m = ncs; m-- > 0;) {
        suf_l[m] = suf_l[m + 1] + bin_l[m];
        suf_r[m] = suf_r[m + 1] + bin_r[m];
      }
      for (std::size_t k = 0; k < ncs; ++k)
        wing_(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(k + ncs * i)) =
            imaged(k * ni) + suf_l[k] - suf_r[k];
    }
  }
}

bool FastInfluence::matches(std::span<const double> deltd) const {
  return deltd.size() == deltd_.size() && std::equal(deltd.begin(), deltd.end(), deltd_.begin());
}

void FastInfluence::matrix(const Wake& wake, const WakeClosure& closure, Eigen::MatrixXd& a) const {
  const Lattice& lat = *lat_;
  const std::size_t n = lat.size();
  const std::size_t ns = static_cast<std::size_t>(lat.nspan);
  const auto lines_l = wing_lines(lat, true), lines_r = wing_lines(lat, false);
  const std::vector<TrailingLine> lines = trailing_lines(lines_l, lines_r, wake);
  // Unit-circulation wake part of every distinct line (left-leg orientation).
  SegmentBatch b;
  std::vector<std::size_t> begin;
  VortexSystem clos;
  std::vector<std::size_t> clos_begin;
  for (const TrailingLine& t : lines) {
    begin.push_back(b.size());
    clos_begin.push_back(clos.closure_g.size());
    Vec3 up = t.wake->te;
    for (const Vec3& down : t.wake->nodes) {
      push_imaged(b, {down, up}, 1.0, images_);
      up = down;
    }
    if (closure.enabled)
      for_each_closure(t.wake->nodes.back(), closure, images_, [&](Vec3 st, Vec3 d, double sign) {
        clos.closure_start.push_back(st);
        clos.closure_dir.push_back(d);
        clos.closure_g.push_back(sign);
      });
  }
  begin.push_back(b.size());
  clos_begin.push_back(clos.closure_g.size());
  // w(r, i) = n_r . (v_left(i) - v_right(i)).
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(ns));
  const std::size_t ntiles = (n + kPointTile - 1) / kPointTile;
  VLMFIG_PARALLEL_FOR(static_cast<double>(n) * (static_cast<double>(b.size())) / static_cast<double>(ntiles))
  for (std::size_t t = 0; t < ntiles; ++t)
  for (std::size_t u = 0; u < lines.size(); ++u)
  for (std::size_t r = t * kPointTile; r < std::min(n, (t + 1) * kPointTile); ++r) {
    const Vec3 p = lat.control[r];
    const Vec3 nr = normals_[r];
    {
      Vec3 v = batch_velocity(b, begin[u], begin[u + 1], p, cut_);
      for (std::size_t j = clos_begin[u]; j < clos_begin[u + 1]; ++j)
        v += clos.closure_g[j] *
             semi_infinite_velocity_cored(clos.closure_start[j], clos.closure_dir[j], p, cut_, 0.0);
      const double vn = dot(nr, v);
      for (const auto& [i, sign] : lines[u].carriers)
        w(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(i)) += sign * vn;
    }
  }
  detail::resize_on_huge_pages(a, static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  const Eigen::Index nc = lat.nchord;
  VLMFIG_PARALLEL_FOR(static_cast<double>(static_cast<Eigen::Index>(n)) * (1.0))
  for (Eigen::Index c = 0; c < static_cast<Eigen::Index>(n); ++c) a.col(c) = wing_.col(c) + w.col(c / nc);
}

StationVelocities station_velocities_fast(const Lattice& lat, const Wake& wake, const ImageSet& images,
                                          const Eigen::VectorXd& gamma, bool all_bound_vortices,
                                          const WakeClosure& closure, double core_radius, KernelCutoffs cut,
                                          bool trailing_edge_only) {
  const int ns = lat.nspan;
  const std::size_t nw = wake.left.empty() || trailing_edge_only ? 0 : wake.left[0].nodes.size() - 1;
  const VortexSystem sys = make_vortex_system(lat, wake, images, gamma, all_bound_vortices, closure);
  StationVelocities out(static_cast<std::size_t>(ns) + 1);
  std::vector<std::pair<std::size_t, std::size_t>> flat;
  for (std::size_t j = 0; j < out.size(); ++j) {
    out[j].assign(nw + 1, Vec3{});
    for (std::size_t l = 0; l <= nw; ++l) flat.emplace_back(j, l);
  }
  std::vector<Vec3> pts(flat.size());
  for (std::size_t q = 0; q < flat.size(); ++q) {
    const std::size_t j = flat[q].first, l = flat[q].second;
    const WakeLine& line = j < static_cast<std::size_t>(ns) ? wake.left[j] : wake.right[static_cast<std::size_t>(ns - 1)];
    pts[q] = l == 0 ? line.te : line.nodes[l - 1];
  }
  const std::vector<Vec3> v = system_velocities(sys, pts, cut, core_radius * core_radius);
  for (std::size_t q = 0; q < flat.size(); ++q) out[flat[q].first][flat[q].second] = v[q];
  return out;
}

std::vector<Vec3> induced_velocities_fast(const Lattice& lat, const Wake& wake, const ImageSet& images,
                                          const Eigen::VectorXd& gamma, const WakeClosure& closure,
                                          std::span<const Vec3> points, std::span<const int> exclude_strip,
                                          KernelCutoffs cut) {
  const VortexSystem sys = make_vortex_system(lat, wake, images, gamma, true, closure);
  std::vector<Vec3> out = system_velocities(sys, std::vector<Vec3>(points.begin(), points.end()), cut, 0.0);
  for (std::size_t q = 0; q < points.size(); ++q) {
    Vec3& v = out[q];
    const int skip = q < exclude_strip.size() ? exclude_strip[q] : -1;
    if (skip >= 0 && skip < lat.nspan) {
      const std::size_t si = static_cast<std::size_t>(skip);
      v -= batch_velocity(sys.segments, sys.bound_begin[si], sys.bound_begin[si + 1], points[q], cut);
    }
  }
  return out;
}

}  // namespace vlmfig
