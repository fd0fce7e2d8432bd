// treecode_test.cpp - the segment treecode (treecode.hpp) against the direct
// Biot-Savart sum on ground-effect lattices, flat and rolled-up wakes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <utility>
#include <string>

#include "scaling_case.hpp"
#include "vlmfig/analysis.hpp"
#include "vlmfig/influence.hpp"
#include "vlmfig/parallel.hpp"
#include "vlmfig/treecode.hpp"

namespace vlmfig {
namespace {

// The vortex system (with ground and mirror images) and the wake stations of
// the 70 deg delta at alpha 15 deg, h/b 0.3 (bench/cases/ge10.toml), n x n,
// 2n wake nodes at 1/n.
struct System {
  VortexSystem sys;
  std::vector<Vec3> points;
};

System delta_system(int n, WakeModel model) {
  const Case c = bench::scaling_delta_case(n, model, 30);
  const PointSolution s = solve_point(c, operating_points(c).at(0));
  ImageSet images;
  images.ground = make_ground_plane(0.3 * s.planform.span, 15.0 * std::numbers::pi / 180.0, true);
  System out;
  out.sys = make_vortex_system(s.lattice, s.wake, images, s.gamma, true, WakeClosure{});
  for (std::size_t j = 0; j <= s.wake.left.size(); ++j) {
    const WakeLine& line = j < s.wake.left.size() ? s.wake.left[j] : s.wake.right.back();
    out.points.push_back(line.te);
    for (std::size_t k = 0; k + 1 < line.nodes.size(); ++k) out.points.push_back(line.nodes[k]);
  }
  return out;
}

std::vector<Vec3> direct(const System& s) {
  std::vector<Vec3> v;
  for (const Vec3& p : s.points) v.push_back(batch_velocity(s.sys.segments, 0, s.sys.segments.size(), p, kWakeCutoffs));
  return v;
}

std::string sci(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3e", x);
  return b;
}

double max_abs(Vec3 v) { return std::max({std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)}); }

// max |v_tree - v_direct| / max |v_direct| (infinity norms over points and components).
double relative_error(const std::vector<Vec3>& t, const std::vector<Vec3>& d) {
  double e = 0.0, m = 0.0;
  for (std::size_t q = 0; q < d.size(); ++q) {
    e = std::max(e, max_abs(t[q] - d[q]));
    m = std::max(m, max_abs(d[q]));
  }
  return e / m;
}

const System& flat16() {
  static const System s = delta_system(16, WakeModel::flat);
  return s;
}

const System& relaxed16() {
  static const System s = delta_system(16, WakeModel::relaxed);
  return s;
}

// The defaults meet the stated bound (kTreecodeTolerance, 1e-8) on a flat
// wake with ground images.
TEST(Treecode, FlatWakeInGroundEffectWithinBound) {
  const System& s = flat16();
  ASSERT_GT(s.sys.segments.size(), 2000u);
  const double e = relative_error(tree_velocities(s.sys.segments, s.points, kWakeCutoffs), direct(s));
  RecordProperty("relative_error", sci(e));
  EXPECT_LT(e, kTreecodeTolerance);
}

// ... and on a relaxed (rolled-up) wake in ground effect.
TEST(Treecode, RelaxedWakeInGroundEffectWithinBound) {
  const System& s = relaxed16();
  const double e = relative_error(tree_velocities(s.sys.segments, s.points, kWakeCutoffs), direct(s));
  RecordProperty("relative_error", sci(e));
  EXPECT_LT(e, kTreecodeTolerance);
}

// The error comes from the far field and falls as the interpolation degree
// rises: a wrong far field (charges, kernel sign, acceptance) would not
// converge. Degree 2 must be visibly inaccurate (else the far field is not
// exercised at all), and each step of 2 in the degree must gain at least a
// factor 5 (measured: 10 to 100) until the error reaches round-off.
TEST(Treecode, ErrorFallsAsDegreeRises) {
  const System& s = relaxed16();
  const std::vector<Vec3> d = direct(s);
  std::vector<double> e;
  for (int p : {2, 4, 6, 8}) {
    TreecodeParams prm = kTreecodeDefaults;
    prm.degree = p;
    e.push_back(relative_error(tree_velocities(s.sys.segments, s.points, kWakeCutoffs, prm), d));
  }
  for (std::size_t i = 0; i < e.size(); ++i) RecordProperty("degree_" + std::to_string(2 * i + 2), sci(e[i]));
  EXPECT_GT(e[0], 1e-6);
  for (std::size_t i = 1; i < e.size(); ++i) EXPECT_LT(e[i], e[i - 1] / 5.0) << "degree " << 2 * i + 2;
  // The MAC too: a smaller theta is more accurate at the same degree.
  TreecodeParams wide = kTreecodeDefaults, tight = kTreecodeDefaults;
  wide.degree = tight.degree = 4;
  wide.theta = 0.7;
  tight.theta = 0.3;
  EXPECT_LT(relative_error(tree_velocities(s.sys.segments, s.points, kWakeCutoffs, tight), d),
            relative_error(tree_velocities(s.sys.segments, s.points, kWakeCutoffs, wide), d) / 5.0);
}

// Bit-for-bit the same with 1 and 2 threads (each point's sum in a fixed
// order, proxy charges per box in a fixed order).
TEST(Treecode, IndependentOfThreadCount) {
  const System s = delta_system(32, WakeModel::flat);
  const int before = thread_count();
  set_thread_count(1);
  const std::vector<Vec3> a = tree_velocities(s.sys.segments, s.points, kWakeCutoffs);
  set_thread_count(2);
  const std::vector<Vec3> b = tree_velocities(s.sys.segments, s.points, kWakeCutoffs);
  set_thread_count(before);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t q = 0; q < a.size(); ++q) {
    EXPECT_EQ(a[q].x, b[q].x) << q;
    EXPECT_EQ(a[q].y, b[q].y) << q;
    EXPECT_EQ(a[q].z, b[q].z) << q;
  }
}

// The relative cut-offs (Model::kernel_cutoffs_relative) meet the bound too.
TEST(Treecode, RelativeCutoffsWithinBound) {
  const System& s = flat16();
  std::vector<Vec3> d;
  for (const Vec3& p : s.points)
    d.push_back(batch_velocity(s.sys.segments, 0, s.sys.segments.size(), p, kRelativeCutoffs));
  EXPECT_LT(relative_error(tree_velocities(s.sys.segments, s.points, kRelativeCutoffs), d), kTreecodeTolerance);
}

TEST(Treecode, RejectsBadParameters) {
  const System& s = flat16();
  for (auto [theta, degree] : {std::pair{1.0, 10}, std::pair{0.0, 10}, std::pair{0.4, 0}, std::pair{0.4, 31}}) {
    TreecodeParams prm;
    prm.theta = theta;
    prm.degree = degree;
    EXPECT_THROW(tree_velocities(s.sys.segments, s.points, kWakeCutoffs, prm), std::invalid_argument);
  }
}

// The dispatch: direct below the threshold, with a vortex core, or when
// switched off; the treecode above it.
TEST(Treecode, DirectFallback) {
  ASSERT_TRUE(treecode());
  const double pairs = treecode_min_pairs();
  EXPECT_EQ(pairs, kTreecodeMinPairs);
  EXPECT_FALSE(use_treecode(1000, static_cast<std::size_t>(pairs / 1000.0) - 1, 0.0));
  EXPECT_TRUE(use_treecode(1000, static_cast<std::size_t>(pairs / 1000.0) + 1, 0.0));
  EXPECT_FALSE(use_treecode(1000, static_cast<std::size_t>(pairs / 1000.0) + 1, 0.05 * 0.05));  // core
  set_treecode(false);
  EXPECT_FALSE(use_treecode(1000, static_cast<std::size_t>(pairs / 1000.0) + 1, 0.0));
  set_treecode(true);
}

// Whole station-velocity sums: below the threshold the tree switch changes
// nothing (bit for bit); with the threshold at 0 the sums change only within
// the bound, and with a core they stay the direct ones.
TEST(Treecode, StationVelocitiesDispatch) {
  Case c;
  c.planform.leading_edge_sweep_deg = {70.0};
  c.lattice.chordwise = 12;
  c.lattice.spanwise = 12;
  c.wake.model = WakeModel::flat;
  c.wake.nodes = 24;
  c.wake.node_spacing = 1.0 / 12;
  c.flight.alpha_deg = {15.0};
  c.flight.height_over_span = {0.3};
  const PointSolution s = solve_point(c, operating_points(c).at(0));
  ImageSet images;
  images.ground = make_ground_plane(0.3 * s.planform.span, 15.0 * std::numbers::pi / 180.0, true);
  const WakeClosure closure{true, {std::cos(0.26), 0.0, std::sin(0.26)}};
  auto run = [&](double core) {
    return station_velocities_fast(s.lattice, s.wake, images, s.gamma, true, closure, core);
  };
  set_treecode(false);
  const StationVelocities d = run(0.0), dc = run(kWakeCoreRadius);
  set_treecode(true);
  const StationVelocities below = run(0.0);
  set_treecode_min_pairs(0.0);
  const StationVelocities tree = run(0.0), tc = run(kWakeCoreRadius);
  set_treecode_min_pairs(kTreecodeMinPairs);
  double e = 0.0, m = 0.0;
  for (std::size_t j = 0; j < d.size(); ++j)
    for (std::size_t l = 0; l < d[j].size(); ++l) {
      EXPECT_EQ(below[j][l].x, d[j][l].x);
      EXPECT_EQ(below[j][l].z, d[j][l].z);
      EXPECT_EQ(tc[j][l].x, dc[j][l].x);
      EXPECT_EQ(tc[j][l].z, dc[j][l].z);
      e = std::max(e, max_abs(tree[j][l] - d[j][l]));
      m = std::max(m, max_abs(d[j][l]));
    }
  EXPECT_GT(e, 0.0);  // the treecode did run
  EXPECT_LT(e / m, kTreecodeTolerance);
}

}  // namespace
}  // namespace vlmfig
