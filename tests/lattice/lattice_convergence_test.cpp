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
