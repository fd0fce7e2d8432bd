// influence.cpp - see influence.hpp.
#include "vlmfig/influence.hpp"

#include <cmath>
#include <utility>

// Rows (control points, station points) are independent: parallel when
// OpenMP is available, identical results either way.
#ifdef _OPENMP
#define VLMFIG_PARALLEL_FOR _Pragma("omp parallel for schedule(dynamic)")
#else
#define VLMFIG_PARALLEL_FOR
#endif

namespace vlmfig {

namespace {

// Wing part of a trailing line: nodes left/right(0..nc-1, i) then the TE point.
std::vector<Vec3> wing_line(const Lattice& lat, int i, bool left) {
  std::vector<Vec3> n;
  for (int k = 0; k < lat.nchord; ++k) n.push_back(left ? lat.left[lat.index(k, i)] : lat.right[lat.index(k, i)]);
  n.push_back(left ? lat.te_left[static_cast<std::size_t>(i)] : lat.te_right[static_cast<std::size_t>(i)]);
  return n;
}

// Segment m of a polyline in "left-leg" orientation: from node m+1
// (downstream, A = QX) to node m (upstream, B = QU), as BIOTVEC builds the
// left legs. A right leg is the same segment reversed (velocity negated).
Segment leg(const std::vector<Vec3>& nodes, std::size_t m) { return {nodes[m + 1], nodes[m]}; }

// Semi-infinite closure after `last`, left-leg orientation (from infinity to
// `last`), with images.
Vec3 closure_velocity(Vec3 last, const WakeClosure& c, Vec3 p, const ImageSet& images, KernelCutoffs cut) {
  Vec3 v = -semi_infinite_velocity(last, c.direction, p, cut);
  // Left mirror: reflection reverses the orientation.
  const Vec3 ml{last.x, -last.y, last.z};
  const Vec3 md{c.direction.x, -c.direction.y, c.direction.z};
  v += semi_infinite_velocity(ml, md, p, cut);
  if (images.ground) {
    auto map_dir = [&](Vec3 s, Vec3 d) {
      const Vec3 a = ground_map(s, *images.ground);
      const Vec3 b = ground_map(s + d, *images.ground);
      const Vec3 e = b - a;
      const double n = std::sqrt(dot(e, e));
      return Vec3{e.x / n, e.y / n, e.z / n};
    };
    v += semi_infinite_velocity(ground_map(last, *images.ground), map_dir(last, c.direction), p, cut);
    v -= semi_infinite_velocity(ground_map(ml, *images.ground), map_dir(ml, md), p, cut);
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
void add_legs_velocity(Vec3& v, const std::vector<std::vector<Vec3>>& lines_l,
                       const std::vector<std::vector<Vec3>>& lines_r, const Wake& wake, int ns, int nc,
                       const Gamma& g, Vec3 p, const ImageSet& images, const WakeClosure& closure) {
  for (int i = 0; i < ns; ++i) {
    const auto& ll = lines_l[static_cast<std::size_t>(i)];
    const auto& lr = lines_r[static_cast<std::size_t>(i)];
    double cum = 0.0;
    for (int m = 0; m < nc; ++m) {
      cum += g(m, i);
      const std::size_t mm = static_cast<std::size_t>(m);
      v += cum * imaged_segment_velocity(leg(ll, mm), p, images, kWakeCutoffs);
      v -= cum * imaged_segment_velocity(leg(lr, mm), p, images, kWakeCutoffs);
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
  std::vector<std::vector<Vec3>> lines_l, lines_r;
  for (int i = 0; i < lat.nspan; ++i) {
    lines_l.push_back(wing_line(lat, i, true));
    lines_r.push_back(wing_line(lat, i, false));
  }
  VLMFIG_PARALLEL_FOR
  for (std::size_t r = 0; r < n; ++r) {
    std::vector<Vec3> suffix_l(static_cast<std::size_t>(nc) + 1), suffix_r(static_cast<std::size_t>(nc) + 1);
    const Vec3 p = lat.control[r];
    for (int i = 0; i < lat.nspan; ++i) {
      const auto& ll = lines_l[static_cast<std::size_t>(i)];
      const auto& lr = lines_r[static_cast<std::size_t>(i)];
      suffix_l[static_cast<std::size_t>(nc)] = {};
      suffix_r[static_cast<std::size_t>(nc)] = {};
      for (int m = nc - 1; m >= 0; --m) {
        const std::size_t mm = static_cast<std::size_t>(m);
        suffix_l[mm] = suffix_l[mm + 1] + imaged_segment_velocity(leg(ll, mm), p, images_, kInfluenceCutoffs);
        suffix_r[mm] = suffix_r[mm + 1] + imaged_segment_velocity(leg(lr, mm), p, images_, kInfluenceCutoffs);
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
  VLMFIG_PARALLEL_FOR
  for (std::size_t r = 0; r < n; ++r) {
    std::vector<Vec3> wl(static_cast<std::size_t>(lat.nspan)), wr(static_cast<std::size_t>(lat.nspan));
    const Vec3 p = lat.control[r];
    for (int i = 0; i < lat.nspan; ++i) {
      const std::size_t ii = static_cast<std::size_t>(i);
      wl[ii] = wake_line_velocity(wake.left[ii], p, images_, closure, kInfluenceCutoffs);
      wr[ii] = wake_line_velocity(wake.right[ii], p, images_, closure, kInfluenceCutoffs);
    }
    const Vec3 nr = normal(deltd[r], dihedral_rad);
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
  std::vector<std::vector<Vec3>> lines_l, lines_r;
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
  VLMFIG_PARALLEL_FOR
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
      add_legs_velocity(v, lines_l, lines_r, wake, ns, nc, g, p, images, closure);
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
  std::vector<std::vector<Vec3>> lines_l, lines_r;
  for (int i = 0; i < ns; ++i) {
    lines_l.push_back(wing_line(lat, i, true));
    lines_r.push_back(wing_line(lat, i, false));
  }
  std::vector<Vec3> out(points.size());
  VLMFIG_PARALLEL_FOR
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
    add_legs_velocity(v, lines_l, lines_r, wake, ns, nc, g, p, images, closure);
    out[q] = v;
  }
  return out;
}

}  // namespace vlmfig
