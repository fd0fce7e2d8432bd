// Issue 12: cosine and uniform lattices of the reference variant converge
// to the same limit and stay well conditioned (70 deg delta, alpha 10 deg,
// flat wake, free air).
//
// Before the scale-free kernel cut-offs (Model::kernel_cutoffs_relative,
// Q23) the cosine lattice's tip panels fell below the listing's absolute
// cut-offs: rcond 4e-4 on 10 x 10 fell to 1.2e-12 on 40 x 40, 60 x 60 and
// 50 x 120 were refused and 50 x 40 returned Kp 2.5 % low.
//
// Richardson: with three lattices N, 2N, 4N (refinement ratio 2) the
// observed order is p = log2((f_N - f_2N) / (f_2N - f_4N)) and the limit
// f_4N + (f_4N - f_2N) / (2^p - 1). The two spacings' limits must agree
// within the sum of their grid-convergence indices (Roache, safety factor
// 1.25 for three grids): GCI = 1.25 |f_4N - f_2N| / (2^p - 1).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "vlmfig/analysis.hpp"

using namespace vlmfig;

namespace {

struct Sample {
  double Kp, Kv, CM, rcond;
};

Sample run(int nc, int ns, Spacing sp) {
  Case c;
  c.lattice = {nc, ns, sp};
  c.wake.model = WakeModel::flat;
  c.flight.alpha_deg = {10.0};
  const PointSolution s = solve_point(c, operating_points(c).at(0));
  return {s.loads.Kp, s.loads.Kv, s.loads.CM, s.rcond};
}

struct Richardson {
  double limit, order, gci;
};

Richardson richardson(double f1, double f2, double f3) {
  const double e12 = f1 - f2, e23 = f2 - f3;
  double p = (e12 != 0.0 && e23 != 0.0 && e12 / e23 > 0.0) ? std::log2(e12 / e23) : 1.0;
  // An order outside (0.5, 4) is not asymptotic: bound it (first order,
  // the conservative choice) so the GCI stays an honest error bar.
  if (!(p > 0.5 && p < 4.0)) p = 1.0;
  const double d = std::pow(2.0, p) - 1.0;
  return {f3 - e23 / d, p, 1.25 * std::fabs(e23) / d};
}

// rcond floor of the solver (solver.hpp kRcondWarnBelow is 1e-10); the
// uniform lattice stays at 2e-4 and above up to 60 x 60, and a well-posed
// discretisation of the same integral equation must not be 1e6 times worse.
constexpr double kWellConditioned = 1e-6;

}  // namespace

TEST(LatticeConvergence, CosineAndUniformConvergeToTheSameLimit) {
  std::vector<Sample> u, c;
  for (int n : {10, 20, 40}) {
    u.push_back(run(n, n, Spacing::uniform));
    c.push_back(run(n, n, Spacing::cosine));
    std::printf("%2d x %2d  uniform Kp %.5f Kv %.4f CM %.5f rcond %.2e | cosine Kp %.5f Kv %.4f CM %.5f rcond %.2e\n",
                n, n, u.back().Kp, u.back().Kv, u.back().CM, u.back().rcond, c.back().Kp, c.back().Kv, c.back().CM,
                c.back().rcond);
    EXPECT_GT(u.back().rcond, kWellConditioned) << n << " uniform";
    EXPECT_GT(c.back().rcond, kWellConditioned) << n << " cosine";
  }
  struct Q {
    const char* name;
    double Sample::*f;
  };
  for (const Q q : {Q{"Kp", &Sample::Kp}, Q{"Kv", &Sample::Kv}, Q{"CM", &Sample::CM}}) {
    const Richardson ru = richardson(u[0].*q.f, u[1].*q.f, u[2].*q.f);
    const Richardson rc = richardson(c[0].*q.f, c[1].*q.f, c[2].*q.f);
    std::printf("%s: uniform limit %.5f (order %.2f, GCI %.5f), cosine limit %.5f (order %.2f, GCI %.5f)\n", q.name,
                ru.limit, ru.order, ru.gci, rc.limit, rc.order, rc.gci);
    EXPECT_LE(std::fabs(ru.limit - rc.limit), ru.gci + rc.gci)
        << q.name << ": limits " << ru.limit << " (uniform) and " << rc.limit << " (cosine) differ by "
        << std::fabs(ru.limit - rc.limit) << ", more than the GCIs' sum " << ru.gci + rc.gci;
  }
}

// The large lattices of reports/performance.md (the 6000-vortex case AVL
// also solves): accepted and well conditioned, and Kp within the GCI band
// of the 40 x 40 sequence's limit.
TEST(LatticeConvergence, FineCosineLatticesAreWellConditioned) {
  const Richardson kp = [] {
    std::vector<double> f;
    for (int n : {10, 20, 40}) f.push_back(run(n, n, Spacing::cosine).Kp);
    return richardson(f[0], f[1], f[2]);
  }();
  for (auto [nc, ns] : {std::pair{60, 60}, std::pair{50, 120}}) {
    const Sample s = run(nc, ns, Spacing::cosine);
    std::printf("%d x %d cosine: Kp %.5f Kv %.4f rcond %.2e (limit %.5f +- %.5f)\n", nc, ns, s.Kp, s.Kv, s.rcond,
                kp.limit, kp.gci);
    EXPECT_GT(s.rcond, kWellConditioned) << nc << " x " << ns;
    // A finer lattice lies between the 40 x 40 value and the limit, i.e.
    // within one GCI (plus the 40 x 40 error it still carries) of it.
    EXPECT_LE(std::fabs(s.Kp - kp.limit), 2.0 * kp.gci) << nc << " x " << ns << " Kp " << s.Kp;
  }
}

// What cosine spacing buys, and where (docs/variants.md, "convergence rate
// of the cosine lattice"). The semicircle rule (strip edges uniform in the
// Glauert angle, control points at the angle midpoints) is a second-order
// quadrature of the span loading's square-root tip behaviour; uniform strips
// leave a first-order tip error. On an unswept rectangle (A = 6, alpha 5,
// flat wake) the observed order of Kp must therefore be at least 1.8 on
// cosine lattices (theory 2, measured 2.36; the margin admits the
// pre-asymptotic 8 x 8) and below 1.3 on uniform ones (theory 1, measured
// 0.92). Breaking the rule (cosine_control_points_glauert = false) gives
// 0.92 on cosine too and fails the first check.
//
// On a swept wing (the same rectangle at 45 deg) both spacings are first
// order: the swept bound vortices and the root kink leave a first-order term
// that no spanwise spacing of this lattice family removes (measured on the
// 70 deg delta: the spanwise change at fixed NCHORD scales like
// NCHORD / NSPAN^2, so N x N refinement is first order). Cosine's error is
// still the smaller: its 16 -> 32 change must be below half the uniform one
// (measured 0.0114 against 0.0342, ratio 0.33; 0.5 leaves room for
// round-off-free differences of a few per cent in either sequence).
namespace {

double rectangle_kp(int n, Spacing sp, double sweep_deg) {
  Case c;
  c.planform.shape = PlanformKind::trapezoid;
  c.planform.span = 6.0;
  c.planform.root_chord = 1.0;
  c.planform.tip_chord = 1.0;
  c.planform.leading_edge_sweep_deg = {sweep_deg};
  c.lattice = {n, n, sp};
  c.wake.model = WakeModel::flat;
  c.flight.alpha_deg = {5.0};
  return solve_point(c, operating_points(c).at(0)).loads.Kp;
}

}  // namespace

TEST(LatticeConvergence, CosineIsSecondOrderUnsweptAndMoreAccurateSwept) {
  auto order = [](double f1, double f2, double f3) { return std::log2((f1 - f2) / (f2 - f3)); };
  double kp[2][2][3];  // [sweep 0 / 45][uniform / cosine][8, 16, 32]
  const double sweeps[2] = {0.0, 45.0};
  for (int w = 0; w < 2; ++w)
    for (int s = 0; s < 2; ++s)
      for (int k = 0; k < 3; ++k)
        kp[w][s][k] = rectangle_kp(8 << k, s == 0 ? Spacing::uniform : Spacing::cosine, sweeps[w]);
  for (int w = 0; w < 2; ++w)
    std::printf("A = 6 rectangle, sweep %2.0f deg: uniform Kp %.6f %.6f %.6f (order %.2f), cosine %.6f %.6f %.6f "
                "(order %.2f)\n",
                sweeps[w], kp[w][0][0], kp[w][0][1], kp[w][0][2], order(kp[w][0][0], kp[w][0][1], kp[w][0][2]),
                kp[w][1][0], kp[w][1][1], kp[w][1][2], order(kp[w][1][0], kp[w][1][1], kp[w][1][2]));
  const double p_cos = order(kp[0][1][0], kp[0][1][1], kp[0][1][2]);
  const double p_uni = order(kp[0][0][0], kp[0][0][1], kp[0][0][2]);
  EXPECT_GE(p_cos, 1.8) << "unswept rectangle: cosine lattice order " << p_cos << ", the semicircle rule gives 2";
  EXPECT_LT(p_uni, 1.3) << "unswept rectangle: uniform lattice order " << p_uni << ", its tip error is first order";
  const double d_cos = std::fabs(kp[1][1][2] - kp[1][1][1]), d_uni = std::fabs(kp[1][0][2] - kp[1][0][1]);
  EXPECT_LT(d_cos, 0.5 * d_uni) << "45 deg rectangle: cosine 16 -> 32 change " << d_cos << ", uniform " << d_uni;
}
