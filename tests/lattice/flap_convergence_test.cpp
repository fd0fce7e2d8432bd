// Issue 22: control power converges with the lattice (reference variant,
// the lattice built around the flaps, the linear deflection model).
//
// The potential increments are asserted; the totals, which add the suction
// analogy's vortex terms (issue 23), are printed.
//
// Each case is run on four similar lattices N x N (N = 6, 12, 24, 48:
// refinement ratio r = 2, chordwise : spanwise fixed; under doubling the
// builder divides every part in the same proportion) with the flap at 0
// and at 5 deg; the increments dCL/ddelta and dCM/ddelta (per deg, secant)
// must change monotonically, and the observed order of the three finest,
// p = ln(e_1 / e_2) / ln r with e the successive changes, must be at least
// 0.8 (issue 22's floor: the listing's per-point flap scheme gives changes
// that do not shrink, or change sign, as the lattice moves across the
// hinge). Both quantities must agree within the finest change with the
// Richardson limit (no drift hiding behind a small band).
//
// The part-span TE flap on the 70 deg delta (hinge x = 0.85 c0 from y =
// 0.05 to 0.28 c0, the flap_derivatives example's) converged at orders
// 0.6 / 0.4 until the strip test of fitted_lattice.cpp took the strip's
// middle: the narrow cosine strip beside a side edge was counted on the
// flap once narrower than the 1e-3 merge tolerance (from 48 strips on).
//
// A = 20 rectangle with a full-span flap (hinge at 75 % chord): at
// mid-span the section's flap lift over its angle-of-attack lift is the
// thin-aerofoil flap effectiveness tau = (pi - theta_h + sin theta_h)/pi,
// cos theta_h = 1 - 2 x_h/c (0.6090 at x_h = 0.75 c: dCl/ddelta = 2 pi tau
// = 3.83 per rad); a full-span flap on a rectangle loads the span like an
// angle of attack, so the 3-D reduction of both is the same, and the
// project's lifting line (which uses tau as its flap model) must agree
// with the lattice's CL_delta / CL_alpha.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "vlmfig/analysis.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/lifting_line.hpp"

using namespace vlmfig;

namespace {

constexpr double kRatio = 2.0;
constexpr int kLattices[] = {6, 12, 24, 48};
// Issue 22's floor for the observed order of the flap derivatives.
constexpr double kMinOrder = 0.8;
// A quantity whose two finest changes are both below this fraction of its
// value is settled (check_sequence).
constexpr double kSettled = 0.005;

struct Increments {
  double dcl, dcm;    // per deg, 0 -> 5 deg
  double dclp, dcmp;  // their potential parts (CL_potential, CM_potential)
};

Increments run(const std::string& wing, int n) {
  const std::string toml = wing + "[lattice]\nchordwise = " + std::to_string(n) + "\nspanwise = " + std::to_string(n) +
                           "\nspacing = \"cosine\"\n";
  const Case c = io::parse_case(toml);
  const Result r = analyze(c);
  const auto& p0 = r.points.at(0).loads;
  const auto& p1 = r.points.at(1).loads;
  for (const PointResult& p : r.points)
    if (p.wake.model == WakeModel::relaxed) {
      EXPECT_TRUE(p.wake.converged) << "N = " << n;
    }
  return {(p1.CL - p0.CL) / 5.0, (p1.CM - p0.CM) / 5.0, (p1.CL_potential - p0.CL_potential) / 5.0,
          (p1.CM_potential - p0.CM_potential) / 5.0};
}

void check_sequence(const char* what, const std::vector<double>& f, bool asserted = true) {
  const double e1 = f[1] - f[0], e2 = f[2] - f[1], e3 = f[3] - f[2];
  std::printf("  %s: %.6f %.6f %.6f %.6f", what, f[0], f[1], f[2], f[3]);
  const double p = std::log(std::fabs(e2 / e3)) / std::log(kRatio);
  const double limit = f[3] + e3 / (std::pow(kRatio, p) - 1.0);
  // Converged below the order's resolution: when the two finest changes
  // are both under kSettled of the value, the three finest lattices agree
  // to well inside the 2 % the default lattice aims at for flap
  // derivatives, and what is left mixes error terms of opposite sign (the
  // rectangle's dCM over 5 deg at h/b 0.1: -0.02549, -0.02545, -0.02551 with the
  // wake tolerance at 0.0005 deg, so not the wake iteration's noise), whose
  // order means nothing. Asserted then: the spread, not the order.
  const bool settled = std::fabs(e2) < kSettled * std::fabs(f[3]) && std::fabs(e3) < kSettled * std::fabs(f[3]);
  std::printf("  order %.2f limit %.6f%s\n", p, limit,
              !asserted ? " (reported)" : settled ? " (settled: both finest changes < 0.5 %)" : "");
  if (!asserted || settled) return;
  ASSERT_TRUE(e1 * e2 > 0.0 && e2 * e3 > 0.0) << what << ": not monotone";
  EXPECT_GE(p, kMinOrder) << what;
  // The finest lattice within its last change of the limit, in the sense
  // the sequence moves (p >= 0.8 at r = 2 gives |limit - f| <= 1.35 |e3|).
  EXPECT_LT(std::fabs(limit - f[3]), 3.0 * std::fabs(e3)) << what;
}

struct FlapCase {
  const char* name;
  std::string toml;  // with deflection_deg = [0.0, 5.0]
};

std::string flat_free(double alpha) {
  return "[wake]\nmodel = \"flat\"\n[flight]\nalpha_deg = " + std::to_string(alpha) + "\n";
}
const std::string kGround = "[wake]\nmodel = \"relaxed\"\n[flight]\nalpha_deg = 12.0\nheight_over_span = 0.1\n";

std::vector<FlapCase> cases() {
  const std::string d65 = "[planform]\nleading_edge_sweep_deg = 65.0\n[reference]\nmoment_x = 0.6\n";
  const std::string d70 = "[planform]\nleading_edge_sweep_deg = 70.0\n[reference]\nmoment_x = 0.6\n";
  const std::string elevon65 = "[[flaps]]\nedge = \"trailing\"\nhinge = [[0.8, 0.0], [1.0, 0.46631]]\n"
                               "deflection_deg = [0.0, 5.0]\n";
  const std::string elevon70 = "[[flaps]]\nedge = \"trailing\"\nhinge = [[0.88, 0.0], [1.0, 0.36397]]\n"
                               "deflection_deg = [0.0, 5.0]\n";
  const std::string le70 = "[[flaps]]\nedge = \"leading\"\nhinge = [[0.25, 0.0], [0.75, 0.2]]\n"
                           "deflection_deg = [0.0, 5.0]\n";
  const std::string rect = "[planform]\nshape = \"trapezoid\"\nspan = 4.0\ntip_chord = 1.0\n[reference]\n"
                           "moment_x = 0.25\n[[flaps]]\nedge = \"trailing\"\nhinge = [[0.75, 0.5], [0.75, 1.5]]\n"
                           "deflection_deg = [0.0, 5.0]\n";
  const std::string part70 = "[[flaps]]\nedge = \"trailing\"\nhinge = [[0.85, 0.05], [0.85, 0.28]]\n"
                             "deflection_deg = [0.0, 5.0]\n";
  return {
      {"65 deg delta, full-span elevon (80 % chord), free air", d65 + flat_free(4.0) + elevon65},
      {"70 deg delta, full-span elevon (88 % chord), free air", d70 + flat_free(4.0) + elevon70},
      {"rectangle, part-span TE flap, free air", rect + flat_free(5.0)},
      {"70 deg delta, LE flap, free air", d70 + flat_free(10.0) + le70},
      {"65 deg delta, full-span elevon, h/b 0.1, relaxed wake", d65 + kGround + elevon65},
      {"70 deg delta, LE flap, h/b 0.1, relaxed wake", d70 + kGround + le70},
      {"70 deg delta, part-span TE flap, free air", d70 + flat_free(10.0) + part70},
      {"70 deg delta, part-span TE flap, h/b 0.1, relaxed wake", d70 + kGround + part70},
      {"rectangle, part-span TE flap, h/b 0.1, relaxed wake", rect + kGround},
  };
}

class FlapConvergence : public ::testing::TestWithParam<std::size_t> {};

}  // namespace

TEST_P(FlapConvergence, DerivativesConvergeAtFirstOrderOrBetter) {
  const FlapCase fc = cases().at(GetParam());
  std::printf("%s\n", fc.name);
  std::vector<double> dcl, dcm, dclp, dcmp;
  for (int n : kLattices) {
    const Increments inc = run(fc.toml, n);
    dcl.push_back(inc.dcl);
    dcm.push_back(inc.dcm);
    dclp.push_back(inc.dclp);
    dcmp.push_back(inc.dcmp);
  }
  // The lattice's part (this issue): the potential increments, asserted.
  check_sequence("dCL_potential/ddelta", dclp);
  check_sequence("dCM_potential/ddelta", dcmp);
  // The totals add the suction analogy's vortex lift and moment, whose
  // convergence is issue 23's (its CM_vortex converges at order 0.5-0.8):
  // reported.
  check_sequence("dCL/ddelta", dcl, false);
  check_sequence("dCM/ddelta", dcm, false);
}

std::string case_name(const ::testing::TestParamInfo<std::size_t>& i) {
  static const char* const names[] = {"Elevon65FreeAir", "Elevon70FreeAir", "RectanglePartSpan",
                                      "Delta70LeadingEdge", "Elevon65Ground", "Delta70LeadingEdgeGround",
                                      "Delta70PartSpan",    "Delta70PartSpanGround", "RectanglePartSpanGround"};
  return names[i.param];
}

INSTANTIATE_TEST_SUITE_P(Issue22, FlapConvergence, ::testing::Range<std::size_t>(0, 9), case_name);

TEST(FlapThinAerofoil, HighAspectRatioSectionMatchesFlapEffectiveness) {
  const double xh = 0.75;
  const double th = std::acos(1.0 - 2.0 * xh);
  const double tau = (std::numbers::pi - th + std::sin(th)) / std::numbers::pi;
  const std::string wing = "[planform]\nshape = \"trapezoid\"\nspan = 20.0\ntip_chord = 1.0\n[wake]\nmodel = \"flat\"\n"
                           "[[flaps]]\nedge = \"trailing\"\nhinge = [[0.75, 0.0], [0.75, 10.0]]\n";
  auto vlm = [&](double alpha, double delta, bool lifting_line) {
    std::string t = wing;
    t.insert(t.find("[[flaps]]"), std::string("[flight]\nalpha_deg = ") + std::to_string(alpha) + "\n" +
                                      (lifting_line ? "[model]\nmethod = \"lifting_line\"\n[lattice]\nspanwise = 80\n"
                                                    : "[lattice]\nchordwise = 24\nspanwise = 60\nspacing = \"cosine\"\n"));
    t += "deflection_deg = " + std::to_string(delta) + "\n";
    const Case c = io::parse_case(t);
    const Result r = analyze_case(c);  // the engine the case names
    const Loads& l = r.points.at(0).loads;
    return std::pair{l.CL_potential, l.strips.empty() ? 0.0 : 2.0 * l.strips.front().circulation};
  };
  const auto a = vlm(2.0, 0.0, false), d = vlm(0.0, 2.0, false);
  const double ratio_root = d.second / a.second;  // section at the root strip (mid-span of the wing)
  const double ratio_total = d.first / a.first;
  const auto la = vlm(2.0, 0.0, true), ld = vlm(0.0, 2.0, true);
  const double ratio_ll = ld.first / la.first;
  std::printf("tau %.4f: lattice mid-span %.4f, lattice CL %.4f, lifting line CL %.4f\n", tau, ratio_root,
              ratio_total, ratio_ll);
  // The lattice's section ratio against thin-aerofoil theory: the
  // discretisation (24 chordwise panels, cosine in each part, the hinge on
  // a lattice line: measured 0.7 % low) and the finite span (the chordwise
  // loading at A = 20 differs from 2-D by O(1/A^2)): 1 %.
  EXPECT_NEAR(ratio_root, tau, 0.01 * tau);
  // The lifting line's flap model is tau itself; its CL ratio and the
  // lattice's differ by the spanwise shape of the loads, equal for a
  // full-span flap: 1 %.
  EXPECT_NEAR(ratio_ll, ratio_total, 0.01 * ratio_total);
}

// Issue 22 item 4: the reference's default lattice (no [lattice] in the
// case; case.hpp effective_lattice) is within its stated error of the
// Richardson limit of four similar lattices (6, 12, 24, 48 squared, cosine;
// limit and order from the three finest) on docs/converge.md's three wings:
// CL within 0.5 % and the potential flap increments within 2 % (the
// targets issue 22 sets; docs/converge.md lists what the default misses:
// the vortex moment's part of CM and of dCM/ddelta).
TEST(DefaultLattice, IsWithinItsStatedErrorOnTheMeasuredWings) {
  struct Wing {
    const char* name;
    std::string toml;  // deflection_deg = [0, d] when it has a flap
    bool flap;
  };
  const Wing wings[] = {
      {"65 deg delta, full-span elevon",
       "[planform]\nleading_edge_sweep_deg = 65.0\n[wake]\nmodel = \"flat\"\n[flight]\nalpha_deg = 4.0\n"
       "[reference]\nmoment_x = 0.6\n[[flaps]]\nedge = \"trailing\"\nhinge = [[0.8, 0.0], [1.0, 0.46631]]\n"
       "deflection_deg = [0.0, 10.0]\n",
       true},
      {"70 deg delta, part-span TE flap, h/b 0.3",
       "[planform]\nleading_edge_sweep_deg = 70.0\n[wake]\nmodel = \"flat\"\n[flight]\nalpha_deg = 10.0\n"
       "height_over_span = 0.3\n[reference]\nmoment_x = 0.6667\n[[flaps]]\nedge = \"trailing\"\n"
       "hinge = [[0.85, 0.05], [0.85, 0.28]]\ndeflection_deg = [0.0, 5.0]\n",
       true},
      {"70 deg delta, h/b 0.2, relaxed wake",
       "[planform]\nleading_edge_sweep_deg = 70.0\n[flight]\nalpha_deg = 15.0\nheight_over_span = 0.2\n", false},
  };
  // Issue 22's targets for the default lattice.
  constexpr double kCLTarget = 0.005, kFlapTarget = 0.02;
  for (const Wing& w : wings) {
    SCOPED_TRACE(w.name);
    std::vector<std::vector<double>> runs;  // per lattice: CL, dCL_potential, dCM_potential
    for (int n : {6, 12, 24, 48}) {
      const std::string lat = n == 24 ? std::string()
                                      : "[lattice]\nchordwise = " + std::to_string(n) +
                                            "\nspanwise = " + std::to_string(n) + "\nspacing = \"cosine\"\n";
      const Case c = io::parse_case(w.toml + lat);
      ASSERT_EQ(c.model.variant, Variant::reference);
      const Result r = analyze(c);
      ASSERT_TRUE(r.lattice.has_value());
      if (n == 24) {  // the default is the measured lattice
        ASSERT_TRUE(r.lattice->variant_default);
        ASSERT_EQ(r.lattice->chordwise, 24);
        ASSERT_EQ(r.lattice->spacing, Spacing::cosine);
      }
      const Loads& a = r.points.at(0).loads;
      std::vector<double> v{a.CL};
      if (w.flap) {
        const Loads& b = r.points.at(1).loads;
        v.push_back(b.CL_potential - a.CL_potential);
        v.push_back(b.CM_potential - a.CM_potential);
      }
      runs.push_back(v);
    }
    for (std::size_t q = 0; q < runs[0].size(); ++q) {
      const double f1 = runs[1][q], f2 = runs[2][q], f3 = runs[3][q];
      const double e2 = f2 - f1, e3 = f3 - f2;
      ASSERT_GT(e2 * e3, 0.0) << "quantity " << q << ": not monotone on the three finest";
      const double p = std::log(e2 / e3) / std::log(kRatio);
      const double limit = f3 + e3 / (std::pow(kRatio, p) - 1.0);
      const double err = std::fabs(f2 - limit) / std::fabs(limit);  // the default (24 x 24)'s
      std::printf("%s, quantity %zu: default %.6f limit %.6f (order %.2f) error %.2f %%\n", w.name, q, f2, limit, p,
                  100.0 * err);
      EXPECT_LT(err, q == 0 ? kCLTarget : kFlapTarget) << "quantity " << q;
    }
  }
}
