// Lattice-convergence study (vlmfig/converge.hpp, issue 13 deliverable 1).
//
// The estimator is checked on sequences whose exact answer is known (f = L +
// C h^p): observed order, Richardson limit and GCI must be recovered to
// round-off of the arithmetic (1e-9 relative: a few dozen operations on
// O(1) numbers with logs and powers, far above 1e-15 x their count and far
// below any discretisation effect); the asymptotic test must accept a pure
// power law and reject a sequence whose order changes between the triples.
// converge() must give, lattice by lattice, exactly what analyze() gives for
// the case with that lattice (same code path: equality to the last bit).
#include <gtest/gtest.h>

#include <cmath>

#include "vlmfig/analysis.hpp"
#include "vlmfig/converge.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/plot/study_plots.hpp"

using namespace vlmfig;

namespace {
constexpr double kArith = 1e-9;

std::vector<double> seq(double L, double C, double p, const std::vector<double>& h, double D = 0.0, double q = 0.0) {
  std::vector<double> v;
  for (double x : h) v.push_back(L + C * std::pow(x, p) + D * std::pow(x, q));
  return v;
}
}  // namespace

TEST(ConvergeEstimate, PurePowerLawConstantRatio) {
  const std::vector<double> h = {1.0 / 4, 1.0 / 8, 1.0 / 16, 1.0 / 32};
  const auto v = seq(2.0, 0.7, 1.5, h);
  const QuantityConvergence q = estimate("f", v, h);
  ASSERT_TRUE(q.order && q.limit && q.gci_fine && q.asymptotic_ratio);
  EXPECT_NEAR(*q.order, 1.5, kArith);
  EXPECT_NEAR(*q.limit, 2.0, kArith);
  EXPECT_NEAR(*q.order_coarse, 1.5, kArith);
  const double f1 = v[3], f2 = v[2];
  EXPECT_NEAR(*q.gci_fine, 1.25 * std::fabs((f2 - f1) / f1) / (std::pow(2.0, 1.5) - 1.0), kArith);
  // Pure power law: R = f1 / f2 exactly (converge.hpp).
  EXPECT_NEAR(*q.asymptotic_ratio, f1 / f2, kArith);
  EXPECT_EQ(q.status, ConvergenceStatus::asymptotic);
  // The GCI band (Fs = 1.25) contains the exact error of the finest value.
  EXPECT_LE(std::fabs(f1 - 2.0), *q.gci_abs);
}

TEST(ConvergeEstimate, PurePowerLawVaryingRatio) {
  // Lattices 6x6, 8x8, 12x12, 20x20: r not constant; Celik's iteration.
  const std::vector<double> h = {1.0 / 6, 1.0 / 8, 1.0 / 12, 1.0 / 20};
  const auto v = seq(-0.3, 2.0, 1.2, h);
  const QuantityConvergence q = estimate("f", v, h);
  ASSERT_TRUE(q.order && q.limit);
  EXPECT_NEAR(*q.order, 1.2, kArith);
  EXPECT_NEAR(*q.limit, -0.3, kArith);
  EXPECT_EQ(q.status, ConvergenceStatus::asymptotic);
}

TEST(ConvergeEstimate, ThreeLatticesAreNotVerified) {
  const std::vector<double> h = {1.0 / 8, 1.0 / 16, 1.0 / 32};
  const QuantityConvergence q = estimate("f", seq(1.0, 1.0, 2.0, h), h);
  ASSERT_TRUE(q.order);
  EXPECT_NEAR(*q.order, 2.0, kArith);
  EXPECT_EQ(q.status, ConvergenceStatus::not_verified);
  EXPECT_FALSE(in_asymptotic_range(q.status));
}

TEST(ConvergeEstimate, OrderChangingBetweenTriplesIsNotAsymptotic) {
  // f = 1 + h + 40 h^3: on the coarse triple the h^3 term dominates.
  const std::vector<double> h = {1.0 / 2, 1.0 / 4, 1.0 / 8, 1.0 / 16};
  const QuantityConvergence q = estimate("f", seq(1.0, 1.0, 1.0, h, 40.0, 3.0), h);
  ASSERT_TRUE(q.asymptotic_ratio);
  EXPECT_GT(std::fabs(*q.asymptotic_ratio - 1.0), kAsymptoticBand) << "R = " << *q.asymptotic_ratio;
  EXPECT_EQ(q.status, ConvergenceStatus::not_asymptotic);
}

TEST(ConvergeEstimate, OscillatingDivergingRoundOffAndTwoLattices) {
  const std::vector<double> h = {1.0 / 4, 1.0 / 8, 1.0 / 16};
  EXPECT_EQ(estimate("f", {1.0, 1.2, 1.1}, h).status, ConvergenceStatus::oscillatory);
  EXPECT_EQ(estimate("f", {1.0, 1.01, 1.03}, h).status, ConvergenceStatus::diverging);
  EXPECT_EQ(estimate("f", {1.0, 1.0, 1.0}, h).status, ConvergenceStatus::round_off);
  const std::vector<double> h2 = {1.0 / 8, 1.0 / 16};
  const QuantityConvergence two = estimate("f", {1.1, 1.05}, h2);
  EXPECT_TRUE(two.order_assumed);
  EXPECT_EQ(two.safety_factor, kSafetyFactorTwo);
  EXPECT_NEAR(*two.limit, 1.0, kArith);  // p = 1, r = 2
  EXPECT_NEAR(*two.gci_fine, 3.0 * 0.05 / 1.05, kArith);
}

TEST(ConvergeEstimate, LatticeListParsing) {
  const auto l = parse_lattice_list("8x8,16x12, 32X32");
  ASSERT_EQ(l.size(), 3u);
  EXPECT_EQ(l[1].chordwise, 16);
  EXPECT_EQ(l[1].spanwise, 12);
  EXPECT_THROW(parse_lattice_list("8x8,sixteen"), InputError);
  EXPECT_THROW(parse_lattice_list("0x4,4x4"), InputError);
}

TEST(Converge, EachLatticeIsExactlyAnalyzeWithThatLattice) {
  const Case c = io::read_case_file(VLMFIG_EXAMPLES_DIR "/flap_derivatives.toml");
  const std::vector<LatticeSize> lats = {{4, 4}, {3, 3}, {6, 5}};  // unsorted on purpose
  const ConvergenceStudy s = converge(c, lats);
  ASSERT_EQ(s.lattices.size(), 3u);
  EXPECT_EQ(s.lattices[0].panels(), 9);
  EXPECT_EQ(s.lattices[2].panels(), 30);
  ASSERT_EQ(s.points.size(), operating_points(c).size());
  for (std::size_t i = 0; i < s.lattices.size(); ++i) {
    Case ci = c;
    ci.lattice.chordwise = s.lattices[i].chordwise;
    ci.lattice.spanwise = s.lattices[i].spanwise;
    ci.derivatives.alpha = ci.derivatives.flaps = true;
    const Result r = analyze(ci);
    for (std::size_t k = 0; k < r.points.size(); ++k) {
      const auto& q = s.points[k].quantities;
      auto val = [&](const std::string& n) {
        for (const auto& x : q)
          if (x.name == n) return *x.values[i];
        ADD_FAILURE() << n << " missing";
        return 0.0;
      };
      const PointResult& p = r.points[k];
      EXPECT_EQ(val("CL"), p.loads.CL);
      EXPECT_EQ(val("CL_v"), p.loads.CL_vortex);
      EXPECT_EQ(val("Kv"), p.loads.Kv);
      EXPECT_EQ(val("CM"), p.loads.CM);
      EXPECT_EQ(val("x_cp"), r.moment_x - p.loads.CM * r.reference_chord / p.loads.CL);
      EXPECT_EQ(val("dCL_dalpha"), *p.derivatives->dCL_dalpha_per_deg);
      EXPECT_EQ(val("dCM_ddelta[0]"), p.derivatives->dCM_ddelta_per_deg.at(0));
    }
  }
  // Every quantity of the issue is present.
  for (const char* n : {"CL", "CL_p", "CL_v", "CM", "x_cp", "Kp", "Kv", "dCL_dalpha", "dCM_dalpha", "dCL_ddelta[0]",
                        "dCM_ddelta[0]"}) {
    bool found = false;
    for (const auto& x : s.points[0].quantities) found = found || x.name == n;
    EXPECT_TRUE(found) << n;
  }
  const std::string json = write_convergence_json(s), table = write_convergence_table(s),
                    svg = plot::write_convergence_svg(s);
  EXPECT_NE(json.find("\"richardson_limit\""), std::string::npos);
  EXPECT_NE(table.find("dCM_ddelta[0]"), std::string::npos);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
}

TEST(Converge, RefusesTooFewOrEqualLattices) {
  const Case c = io::read_case_file(VLMFIG_EXAMPLES_DIR "/flap_derivatives.toml");
  EXPECT_THROW(converge(c, {{4, 4}}), InputError);
  EXPECT_THROW(converge(c, {{4, 4}, {2, 8}}), InputError);
}
