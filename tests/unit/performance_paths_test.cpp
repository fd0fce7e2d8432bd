// The reference fast path (influence.hpp FastInfluence, station/induced
// velocities through the batch kernel, DenseSolver::refine) against the
// scalar path the legacy variant uses, which is an independent
// implementation of the same vortex system (per-segment pow kernel, its own
// image loop, no merged lines, no kept wing part, a fresh LU per solve).
#include <cmath>
#include <limits>
#include <random>

#include "scaling_case.hpp"
#include "test_util.hpp"
#include "vlmfig/analysis.hpp"
#include "vlmfig/images.hpp"
#include "vlmfig/influence.hpp"
#include "vlmfig/kernels.hpp"
#include "vlmfig/solver.hpp"

using namespace vlmfig;

namespace {

// A relaxed-wake reference case on the 70 deg delta: n x n, 2n wake nodes.
Case delta(int n, std::optional<double> h_over_b) {
  return bench::scaling_delta_case(n, WakeModel::relaxed, 4, h_over_b);
}

double max_abs(const std::vector<Vec3>& v) {
  double m = 0.0;
  for (const Vec3& p : v) m = std::max({m, std::fabs(p.x), std::fabs(p.y), std::fabs(p.z)});
  return m;
}

// Rounding of a sum of a few thousand O(1/(4 pi d)) terms: the two kernels
// (sqrt vs pow, FMA vs separate operations, different summation orders)
// differ by a few hundred ulps of the largest term at most.
constexpr double kRoundOff = 1e-11;

}  // namespace

TEST(PerformancePaths, BatchKernelMatchesScalarKernel) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SegmentBatch b;
  std::vector<Segment> segs;
  std::vector<double> g;
  for (int i = 0; i < 1000; ++i) {
    segs.push_back({{u(rng), u(rng), u(rng)}, {u(rng), u(rng), u(rng)}});
    g.push_back(u(rng));
    b.push(segs.back(), g.back());
  }
  // A point on one segment's line and one at an endpoint exercise the cut-offs;
  // the scalar kernel is the listing's formula (three divisions, |r0| rooted
  // for the relative cut-off), the batch kernel's is rearranged (one
  // division, squared comparison): both cut-off kinds, both bodies.
  // Two points off segment 7's line, beside its end b at 1e-12 and 1e-7 of
  // its length: the relative radius cut-off (1e-10 |r0|) drops the b term at
  // the first and keeps it at the second, where that term dominates the sum.
  const Vec3 on_line = segs[3].a + 0.5 * (segs[3].b - segs[3].a);
  const Vec3 r07 = segs[7].b - segs[7].a;
  const Vec3 side = cross(r07, Vec3{0.0, 0.0, 1.0});  // perpendicular to segment 7
  const Vec3 unit_side = (1.0 / std::sqrt(dot(side, side))) * side;
  const Vec3 near_inside = segs[7].b + (1e-12 * std::sqrt(dot(r07, r07))) * unit_side;
  const Vec3 near_outside = segs[7].b + (1e-7 * std::sqrt(dot(r07, r07))) * unit_side;
  for (const KernelCutoffs cut : {kWakeCutoffs, kRelativeCutoffs}) {
    for (const Vec3 p : {Vec3{0.1, -0.2, 0.3}, on_line, segs[5].b, near_inside, near_outside}) {
      for (bool simd : {false, true}) {
        set_simd_kernels(simd);
        Vec3 expected{};
        for (std::size_t j = 0; j < segs.size(); ++j) expected += g[j] * segment_velocity(segs[j], p, cut);
        const Vec3 got = batch_velocity(b, 0, b.size(), p, cut);
        const double scale = std::max({std::fabs(expected.x), std::fabs(expected.y), std::fabs(expected.z), 1.0});
        EXPECT_NEAR(got.x, expected.x, kRoundOff * scale) << "simd " << simd << " relative " << cut.relative;
        EXPECT_NEAR(got.y, expected.y, kRoundOff * scale) << "simd " << simd << " relative " << cut.relative;
        EXPECT_NEAR(got.z, expected.z, kRoundOff * scale) << "simd " << simd << " relative " << cut.relative;
      }
    }
  }
  set_simd_kernels(true);
}

TEST(PerformancePaths, CoreLeavesFarFieldAndBoundsNearField) {
  // Straight segment along x; at distance d the core factor is d^2/(d^2+delta^2).
  SegmentBatch b;
  b.push({{-1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}}, 1.0);
  const double delta = kWakeCoreRadius;
  for (double d : {0.001, 0.01, 0.1, 1.0}) {
    const Vec3 p{0.0, 0.0, d};
    const Vec3 bare = batch_velocity(b, 0, 1, p, kWakeCutoffs);
    const Vec3 cored = batch_velocity(b, 0, 1, p, kWakeCutoffs, delta * delta);
    // Closed form ratio; 1e-13: a few roundings of O(1) quantities.
    EXPECT_TRUE(test::near_rel(cored.y, bare.y * d * d / (d * d + delta * delta), 1e-13)) << d;
  }
  // The cored velocity never exceeds Gamma/(4 pi delta) * 2 (both ends at infinity: 1/(2 pi d) max 1/(4 pi delta)).
  for (double d = 1e-4; d < 0.2; d *= 1.3) {
    const Vec3 v = batch_velocity(b, 0, 1, {0.0, 0.0, d}, kWakeCutoffs, delta * delta);
    EXPECT_LE(std::fabs(v.y), 1.0 / (4.0 * std::numbers::pi * delta) * (1.0 + 1e-12));
  }
}

TEST(PerformancePaths, MatrixAndStationVelocitiesMatchScalarPath) {
  for (std::optional<double> h : {std::optional<double>{}, std::optional<double>{0.2}}) {
    Case c = delta(6, h);
    const OperatingPoint op = operating_points(c).at(0);
    const PointSolution s = solve_point(c, op);  // a relaxed (curved) wake
    const double alpha = op.alpha_deg * std::numbers::pi / 180.0;
    ImageSet images;
    if (h) images.ground = make_ground_plane(*h * s.planform.span, alpha, true);
    const WakeClosure closure{true, {std::cos(alpha), 0.0, std::sin(alpha)}};
    std::vector<double> deltd(s.lattice.size(), 0.0);
    const Eigen::MatrixXd scalar = InfluenceAssembler(s.lattice, images).matrix(s.wake, deltd, 0.0, closure);
    const double scale = scalar.cwiseAbs().maxCoeff();
    for (bool simd : {true, false}) {  // both kernel bodies of the fast assembler
      set_simd_kernels(simd);
      Eigen::MatrixXd fast;
      FastInfluence(s.lattice, images, deltd, 0.0).matrix(s.wake, closure, fast);
      ASSERT_EQ(fast.rows(), scalar.rows());
      EXPECT_LE((fast - scalar).cwiseAbs().maxCoeff(), kRoundOff * scale) << "simd " << simd;
    }
    set_simd_kernels(true);

    const StationVelocities vs = station_velocities(s.lattice, s.wake, images, s.gamma, true, closure);
    const StationVelocities vf = station_velocities_fast(s.lattice, s.wake, images, s.gamma, true, closure);
    ASSERT_EQ(vs.size(), vf.size());
    for (std::size_t j = 0; j < vs.size(); ++j) {
      ASSERT_EQ(vs[j].size(), vf[j].size());
      const double sc = std::max(max_abs(vs[j]), 1.0);
      for (std::size_t l = 0; l < vs[j].size(); ++l) {
        EXPECT_NEAR(vf[j][l].x, vs[j][l].x, kRoundOff * sc);
        EXPECT_NEAR(vf[j][l].y, vs[j][l].y, kRoundOff * sc);
        EXPECT_NEAR(vf[j][l].z, vs[j][l].z, kRoundOff * sc);
      }
    }
    // The trailing-edge stations alone (the strip downwash WI): the same
    // values to the bit (each station's sum runs over the same segments in
    // the same order), one station per line.
    const StationVelocities vt =
        station_velocities_fast(s.lattice, s.wake, images, s.gamma, true, closure, 0.0, kWakeCutoffs, true);
    ASSERT_EQ(vt.size(), vf.size());
    for (std::size_t j = 0; j < vt.size(); ++j) {
      ASSERT_EQ(vt[j].size(), 1u);
      EXPECT_EQ(vt[j][0].x, vf[j][0].x);
      EXPECT_EQ(vt[j][0].y, vf[j][0].y);
      EXPECT_EQ(vt[j][0].z, vf[j][0].z);
    }
    // Only the last bound vortex (Q5 quirk) and points off the sheet.
    const StationVelocities ls = station_velocities(s.lattice, s.wake, images, s.gamma, false, closure);
    const StationVelocities lf = station_velocities_fast(s.lattice, s.wake, images, s.gamma, false, closure);
    EXPECT_NEAR(lf[2][3].z, ls[2][3].z, kRoundOff * std::max(max_abs(ls[2]), 1.0));
    std::vector<Vec3> pts{{0.5, 0.05, 0.02}, {0.9, 0.2, -0.01}};
    std::vector<int> ex{-1, 1};
    const auto is = induced_velocities(s.lattice, s.wake, images, s.gamma, closure, pts, ex);
    const auto iff = induced_velocities_fast(s.lattice, s.wake, images, s.gamma, closure, pts, ex);
    for (std::size_t q = 0; q < pts.size(); ++q) {
      EXPECT_NEAR(iff[q].x, is[q].x, kRoundOff * std::max(max_abs(is), 1.0));
      EXPECT_NEAR(iff[q].z, is[q].z, kRoundOff * std::max(max_abs(is), 1.0));
    }
  }
}

TEST(PerformancePaths, RefinementSolvesANearbyMatrix) {
  // a1 = a0 + a rank-3 perturbation (like a wake update: columns of a strip).
  std::mt19937 rng(11);
  std::normal_distribution<double> n01;
  const int n = 60;
  Eigen::MatrixXd a0(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) a0(i, j) = n01(rng) + (i == j ? 3.0 * n : 0.0);
  Eigen::MatrixXd a1 = a0;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < n; ++i) a1(i, j) += 0.5 * n01(rng);
  Eigen::VectorXd b(n);
  for (int i = 0; i < n; ++i) b(i) = n01(rng);
  DenseSolver s;
  ASSERT_TRUE(s.factorize(a0).ok);
  Eigen::VectorXd x;  // empty: refine starts from LU0^-1 b
  int steps = 0;
  ASSERT_TRUE(s.refine(a1, b, x, steps).ok);
  EXPECT_GT(steps, 0);
  // Reference: Eigen's full-pivoting LU of a1 (another factorisation).
  const Eigen::VectorXd ref = a1.fullPivLu().solve(b);
  // Backward error 1e-14 (kRefineTolerance) times a condition number ~ 1.
  EXPECT_LE((x - ref).lpNorm<Eigen::Infinity>(), 1e-12 * ref.lpNorm<Eigen::Infinity>());
  // A matrix far from the factorised one: refinement reports the stall
  // (the caller then factors again) instead of returning a wrong answer.
  Eigen::MatrixXd far = -a0;
  Eigen::VectorXd y;
  EXPECT_FALSE(s.refine(far, b, y, steps).ok);
}

TEST(PerformancePaths, ReferenceAnalysisMatchesScalarPath) {
  // Variant legacy with every reference switch on runs the scalar path with
  // the reference model (the variant selects the arithmetic only).
  Case fast = delta(6, 0.25);
  fast.model = model_preset(Variant::reference);
  fast.model.wake_vortex_core = false;  // the scalar path has no core
  // The scalar path keeps the listing's absolute kernel cut-offs (Q23 acts
  // on the reference kernels only); without the core they matter for the
  // wake's self-induction, so compare with the listing's on both.
  fast.model.kernel_cutoffs_relative = false;
  Case scalar = fast;
  scalar.model.variant = Variant::legacy;
  const Result rf = analyze(fast), rs = analyze(scalar);
  ASSERT_EQ(rf.points.size(), 1u);
  const Loads& lf = rf.points[0].loads;
  const Loads& ls = rs.points[0].loads;
  // 1e-9: the iteration (4 solves, 3 wake moves) amplifies the 1e-13
  // differences of the velocities; docs/performance.md (examples agree to
  // < 1e-9 relative).
  EXPECT_TRUE(test::near_rel(lf.CL, ls.CL, 1e-9));
  EXPECT_TRUE(test::near_rel(lf.CM, ls.CM, 1e-9));
  EXPECT_TRUE(test::near_rel(lf.Kv, ls.Kv, 1e-9));
  EXPECT_EQ(rf.points[0].wake.iterations, rs.points[0].wake.iterations);
}
