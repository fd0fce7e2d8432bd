// The numerical lifting line (lifting_line.hpp) against closed forms and the
// vortex lattice (ctest label lifting_line):
//  1. elliptic wing vs Prandtl: CL = a0 alpha / (1 + a0/(pi A)), CDi =
//     CL^2/(pi A), near field = Trefftz;
//  2. rectangular wing vs the Glauert Fourier solution of Prandtl's equation;
//  3. ground effect: image symmetry, Wieselsberger's ratio, and the
//     difference from the vortex lattice explained by the chordwise
//     (3/4-chord) ground effect the lifting line does not have;
//  4. bad input.
// Tolerances come from the resolution (Richardson estimates from N, 2N, 4N
// sections) and from alpha: a flat wing's CL/alpha is even in alpha (the
// wing at -alpha is the mirror image of the wing at +alpha, legs included),
// so the nonlinear solve differs from the small-angle closed form by
// O(alpha^2) (7.6e-5 at 0.5 deg).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "vlmfig/analysis.hpp"
#include "vlmfig/flapping.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/lifting_line.hpp"

using namespace vlmfig;

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
constexpr double kAlphaDeg = 0.5;
const double kAlphaSquared = (kAlphaDeg * kDeg) * (kAlphaDeg * kDeg);

Case wing(PlanformKind shape, double aspect, double taper, int sections, double alpha_deg = kAlphaDeg) {
  Case c;
  c.method = Method::lifting_line;
  c.planform.shape = shape;
  c.planform.root_chord = 1.0;
  if (shape == PlanformKind::elliptic) {
    c.planform.span = aspect * kPi / 4.0;  // A = 4 b / (pi c0)
  } else {
    // Straight unswept quarter-chord line: tan(Lambda_LE) = (1 - taper) / (4 s).
    c.planform.tip_chord = taper;
    c.planform.span = aspect * (1.0 + taper) / 2.0;
    c.planform.leading_edge_sweep_deg = {std::atan((1.0 - taper) / (2.0 * c.planform.span)) / kDeg};
  }
  c.lattice.spanwise = sections;
  c.flight.alpha_deg = {alpha_deg};
  return c;
}

LiftingLineSolution solve(const Case& c, std::optional<double> h = std::nullopt) {
  OperatingPoint op = operating_points(c).front();
  op.height_over_span = h;
  return solve_lifting_line(c, op);
}

struct Richardson {
  double f3 = 0.0, value = 0.0, error = 0.0, order = 0.0;
};
template <class F>
Richardson refine(F f, int n) {
  const double f1 = f(n), f2 = f(2 * n), f3 = f(4 * n);
  Richardson r;
  r.f3 = f3;
  r.order = std::log2(std::fabs((f1 - f2) / (f2 - f3)));
  r.value = f3 + (f3 - f2) / (std::pow(2.0, r.order) - 1.0);
  r.error = std::fabs(f3 - r.value);
  EXPECT_LT(std::fabs(f2 - f3), std::fabs(f1 - f2)) << "not converging";
  return r;
}

// Glauert's solution of Prandtl's equation for a rectangle (section slope
// 2 pi), odd terms, collocation at theta_m = m pi / (2N): written here
// independently of the engine (as in tests/unit/analytic_test.cpp).
double glauert_rectangle(double aspect, int nterms) {
  Eigen::MatrixXd m(nterms, nterms);
  const Eigen::VectorXd rhs = Eigen::VectorXd::Ones(nterms);
  for (int r = 0; r < nterms; ++r) {
    const double th = (r + 1) * kPi / (2.0 * nterms);
    for (int c = 0; c < nterms; ++c) {
      const int n = 2 * c + 1;
      m(r, c) = std::sin(n * th) * (2.0 * aspect / kPi + n / std::sin(th));
    }
  }
  return kPi * aspect * m.partialPivLu().solve(rhs)(0);
}
}  // namespace

TEST(LiftingLine, EllipticWingAgainstPrandtl) {
  for (double A : {4.0, 8.0, 14.0}) {
    const double a = kAlphaDeg * kDeg;
    const double prandtl = 2.0 * kPi * a / (1.0 + 2.0 / A);
    const Richardson cl = refine([&](int n) { return solve(wing(PlanformKind::elliptic, A, 0, n)).loads.CL; }, 20);
    const LiftingLineSolution s = solve(wing(PlanformKind::elliptic, A, 0, 80));
    const double cdi_closed = s.loads.CL * s.loads.CL / (kPi * A);
    std::printf("elliptic A = %4.1f: CL(80) / Prandtl - 1 = %+.2e, extrapolated %+.2e (order %.2f, e_disc %.1e); "
                "CDi / (CL^2/(pi A)) - 1 = %+.2e, Trefftz %+.2e; Newton %d steps\n",
                A, cl.f3 / prandtl - 1.0, cl.value / prandtl - 1.0, cl.order, cl.error / prandtl,
                s.record.CDi / cdi_closed - 1.0, s.record.CDi_trefftz / cdi_closed - 1.0, s.record.iterations);
    EXPECT_TRUE(s.record.converged);
    // Extrapolated: its own error is below the estimate at 80 sections;
    // plus the O(alpha^2) of the nonlinear solve.
    EXPECT_NEAR(cl.value / prandtl, 1.0, cl.error / prandtl + kAlphaSquared);
    // At 80 sections: within twice the estimated discretisation error.
    EXPECT_NEAR(cl.f3 / prandtl, 1.0, 2.0 * cl.error / prandtl + kAlphaSquared);
    // Elliptic loading: induced drag of the (discrete) elliptic load, to the
    // CL error squared's order plus alpha^2.
    EXPECT_NEAR(s.record.CDi / cdi_closed, 1.0, 2.0 * cl.error / prandtl + kAlphaSquared);
    EXPECT_NEAR(s.record.CDi_trefftz / cdi_closed, 1.0, 2.0 * cl.error / prandtl + kAlphaSquared);
    // The downwash is uniform: the section lift coefficients become equal
    // as the sections are refined (the spread at least halves from 40 to
    // 80 sections) over the inner 90 % of the span. (The outermost sections
    // divide a small circulation by a chord going to 0 and keep an O(1e-3)
    // deviation that does not enter the wing's CL at the same order.)
    auto spread = [](const LiftingLineSolution& x) {
      double lo = 1e300, hi = -1e300;
      for (std::size_t i = 0; i < x.section_cl.size(); ++i)
        if (std::fabs(x.control[i].y) <= 0.9 * x.planform.semi_span)
          lo = std::min(lo, x.section_cl[i]), hi = std::max(hi, x.section_cl[i]);
      return (hi - lo) / hi;
    };
    const double s40 = spread(solve(wing(PlanformKind::elliptic, A, 0, 40))), s80 = spread(s);
    std::printf("  section cl spread: 40 sections %.2e, 80 sections %.2e\n", s40, s80);
    EXPECT_LT(s80, 0.5 * s40) << "section cl does not tend to uniform";
  }
}

TEST(LiftingLine, RectangularWingAgainstGlauert) {
  // Glauert's 80-term series is converged to 1e-4 relative (analytic_test);
  // the lifting line converges more slowly on the rectangle (the tip's
  // square-root load), hence a refinement from 40 sections.
  constexpr double kSeries = 1e-4;
  for (double A : {6.0, 10.0}) {
    const double a = kAlphaDeg * kDeg;
    const double glauert = glauert_rectangle(A, 80) * a;
    const Richardson cl = refine([&](int n) { return solve(wing(PlanformKind::trapezoid, A, 1.0, n)).loads.CL; }, 40);
    std::printf("rectangle A = %4.1f: CL(160) / Glauert - 1 = %+.2e, extrapolated %+.2e (order %.2f, e_disc %.1e)\n",
                A, cl.f3 / glauert - 1.0, cl.value / glauert - 1.0, cl.order, cl.error / glauert);
    EXPECT_NEAR(cl.value / glauert, 1.0, cl.error / glauert + kSeries + kAlphaSquared);
  }
}

TEST(LiftingLine, NearFieldAndTrefftzDragAgreeOnTaperedAndTwistedWings) {
  // Both are the induced drag of the same vortex system: on a wing with a
  // straight unswept quarter-chord line the near-field velocity at the bound
  // line is half the Trefftz-plane velocity of the same legs, up to the
  // legs' departure from one plane (along the free stream and the twisted
  // chords): second order in the angles, bound (alpha + |twist|)^2 (the
  // wing at -alpha with the twist reversed is the mirror image), plus the
  // resolution. (On a swept, kinked quarter-chord line they differ by more
  // and the near-field value does not converge: docs/lifting-line.md.)
  Case c = wing(PlanformKind::trapezoid, 9.0, 0.4, 80);
  c.surface.twist_tip_deg = -3.0;
  const double angles = (kAlphaDeg + 3.0) * kDeg;
  const Richardson cl = refine([&](int n) {
    Case d = c;
    d.lattice.spanwise = n;
    return solve(d).loads.CL;
  }, 20);
  const LiftingLineSolution s = solve(c);
  std::printf("tapered 0.4, A = 9, twist -3 deg: CDi near field %.6e, Trefftz %.6e (ratio - 1 = %+.2e)\n",
              s.record.CDi, s.record.CDi_trefftz, s.record.CDi / s.record.CDi_trefftz - 1.0);
  EXPECT_NEAR(s.record.CDi / s.record.CDi_trefftz, 1.0, 2.0 * cl.error / std::fabs(cl.f3) + angles * angles);
}

TEST(LiftingLine, MirrorSymmetricAndLinearInFlapAndTwist) {
  // Symmetric load (the two halves are solved as independent unknowns):
  // round-off of a 2N x 2N solve, 1e-12 relative.
  Case c = wing(PlanformKind::trapezoid, 8.0, 0.5, 30, 4.0);
  c.planform.leading_edge_sweep_deg = {25.0};
  c.planform.dihedral_deg = 5.0;
  const LiftingLineSolution s = solve(c, 0.3);
  const auto n = s.gamma.size();
  for (Eigen::Index i = 0; i < n / 2; ++i)
    EXPECT_NEAR(s.gamma(i), s.gamma(n - 1 - i), 1e-12 * s.gamma.cwiseAbs().maxCoeff());
  // A full-chord "flap" over the whole span (hinge on the leading edge,
  // effectiveness 1) is the same as raising alpha by its deflection on a
  // flat unswept wing: exact identity of the section angles, 1e-12.
  Case f = wing(PlanformKind::trapezoid, 8.0, 1.0, 30, 2.0);
  f.flaps.push_back({FlapEdge::trailing, {{{0.0, 0.0}, {0.0, 4.0}}}, {1.5}});
  Case g = wing(PlanformKind::trapezoid, 8.0, 1.0, 30, 2.0);
  g.surface.twist_tip_deg = 0.0;
  const double cl_flap = solve_lifting_line(f, operating_points(f).front()).loads.CL;
  // Same angle to the chord through twist: a uniform twist is not a [surface]
  // input, so compare with alpha + 1.5 deg minus the leg tilt: linear
  // solution (CL_linear) only, where the legs' direction does not enter.
  g.flight.alpha_deg = {3.5};
  const LiftingLineSolution sf = solve_lifting_line(f, operating_points(f).front());
  const LiftingLineSolution sg = solve(g);
  std::printf("full-chord flap 1.5 deg at alpha 2: CL %.6f (linear %.6f); alpha 3.5: CL %.6f (linear %.6f)\n", cl_flap,
              sf.record.CL_linear, sg.loads.CL, sg.record.CL_linear);
  // The linearised solutions differ only through the legs' direction
  // (alpha 2 vs 3.5 deg): first order in the 1.5 deg difference times the
  // angle, bound 3.5 deg x 1.5 deg.
  EXPECT_NEAR(sf.record.CL_linear / sg.record.CL_linear, 1.0, 3.5 * kDeg * 1.5 * kDeg);
}

TEST(LiftingLine, GroundEffectAgainstWieselsbergerAndTheLattice) {
  // Wieselsberger's ratio of induced drag in and out of ground effect at the
  // same CL, 1 - (1 - 1.32 h/b)/(1.05 + 7.4 h/b), stated for 0.033 < h/b <
  // 0.25 (lifting_line README): a fit to image-vortex results for
  // elliptic loading. Phillips & Hunsaker (2013) find the numerical lifting
  // line within a few per cent of it; asserted: within 2 % of the drag
  // reduction 1 - ratio (the fit carries 2-3 digits: 7.4 +- 0.05 alone moves
  // 1 - ratio by up to 0.7 % at h/b = 0.25; project allowance 2 %).
  const double A = 8.0;
  for (double hb : {0.05, 0.1, 0.15, 0.25}) {
    // alpha 0.5 deg: the lifting line stays at h (root trailing edge) to
    // 0.75 c sin(alpha) / b = 2e-4 b.
    const Case c = wing(PlanformKind::elliptic, A, 0, 60, 0.5);
    const LiftingLineSolution fa = solve(c), ge = solve(c, hb);
    // Same CL: CDi scales as CL^2 for a fixed load shape (linear sections).
    const double ratio = (ge.record.CDi / (ge.loads.CL * ge.loads.CL)) / (fa.record.CDi / (fa.loads.CL * fa.loads.CL));
    const double wiesel = 1.0 - (1.0 - 1.32 * hb) / (1.05 + 7.4 * hb);
    std::printf("elliptic A = 8, h/b = %.3f: CDi_GE/CDi_inf at equal CL = %.4f (Trefftz %.4f), Wieselsberger %.4f; "
                "CL_GE/CL_inf at equal alpha %.4f\n",
                hb, ratio,
                (ge.record.CDi_trefftz / (ge.loads.CL * ge.loads.CL)) /
                    (fa.record.CDi_trefftz / (fa.loads.CL * fa.loads.CL)),
                wiesel, ge.loads.CL / fa.loads.CL);
    EXPECT_NEAR(1.0 - ratio, 1.0 - wiesel, 0.02 * (1.0 - wiesel)) << hb;
  }
}

TEST(LiftingLine, GroundEffectDifferenceFromTheLatticeIsTheChordwiseTerm) {
  // The lattice collocates at the 3/4-chord point, the lifting line at the
  // bound vortex. In 2-D thin-airfoil theory with one vortex at c/4 and
  // tangency at 3c/4 (Pistolesi), the ground image raises the lift by the
  // factor 1 + (c/4h)^2 to leading order in c/h; the lifting line lacks this
  // term. In 3-D it acts on the section's angle, so the wing's lift ratio
  // gains (CL_alpha / a0) (c/4h)^2. Asserted: the lattice's lift ratio minus
  // the lifting line's equals that, with the mean chord, to the first
  // neglected order (relative c/4h) plus 2e-3 for the resolution of the two
  // ratios (each engine's ratio converges to ~1e-3 at these grids).
  for (double A : {6.0, 14.0})
    for (double taper : {1.0, 0.4})
      for (double hb : {0.1, 0.25, 1.0}) {
        const double alpha = 2.0;
        Case ll = wing(PlanformKind::trapezoid, A, taper, 40, alpha);
        Case vl = ll;
        vl.method = Method::vortex_lattice;
        vl.lattice = {6, 40, Spacing::cosine};
        vl.wake.model = WakeModel::flat;
        const double r_ll = solve(ll, hb).loads.CL / solve(ll).loads.CL;
        OperatingPoint op = operating_points(vl).front();
        // The lattice's attached-flow (potential) lift: the suction analogy's
        // vortex lift has no counterpart in the lifting line.
        const double cl_vl_inf = solve_point(vl, op).loads.CL_potential;
        op.height_over_span = hb;
        const double r_vl = solve_point(vl, op).loads.CL_potential / cl_vl_inf;
        const double cbar = (1.0 + taper) / 2.0;  // root chords
        const double h = hb * A * cbar;             // b = A cbar
        const double e = cbar / (4.0 * h);
        const double slope_ratio = solve(ll).loads.CL / (2.0 * kPi * alpha * kDeg);
        const double predicted = slope_ratio * e * e;
        std::printf("A = %4.1f taper %.1f h/b = %.2f: CL_GE/CL_inf lifting line %.4f, lattice %.4f, difference %.4f, "
                    "chordwise term %.4f\n",
                    A, taper, hb, r_ll, r_vl, r_vl - r_ll, predicted);
        EXPECT_NEAR(r_vl - r_ll, predicted, predicted * e * 2.0 + 2e-3) << A << " " << taper << " " << hb;
      }
}

TEST(LiftingLine, BadInputIsRefusedWithKeyValueAndRule) {
  auto err = [](const std::string& t) {
    try {
      (void)io::parse_case(t);
    } catch (const io::CaseError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string w = "[planform]\nshape = \"trapezoid\"\nspan = 8\ntip_chord = 1\n";
  EXPECT_EQ(err(w + "[model]\nmethod = \"panel\"\n"),
            "model.method = \"panel\": must be \"vortex_lattice\" or \"lifting_line\"");
  EXPECT_EQ(err(w + "[model]\nmethod = \"lifting_line\"\n[section]\nlift_slope_per_rad = -1\n"),
            "section.lift_slope_per_rad = -1: must be finite and > 0");
  EXPECT_NE(err(w + "[model]\nmethod = \"lifting_line\"\n[section]\npolar = \"no-such-file.csv\"\n")
                .find("section.polar = 'no-such-file.csv': cannot be read"),
            std::string::npos);
  EXPECT_NE(err(w + "[model]\nmethod = \"lifting_line\"\n[[flaps]]\nedge = \"leading\"\nhinge = [[0.1, 0], [0.2, 2]]\n")
                .find("the lifting line takes trailing-edge flaps only"),
            std::string::npos);
  EXPECT_EQ(err(w + "[model]\nmethod = \"lifting_line\"\nlifting_line = \"weissinger\"\n"),
            "model.lifting_line = \"weissinger\": must be \"goates_hunsaker\" or \"phillips_snyder\"");
  // Default resolution when [lattice] spanwise is not given; the default
  // formulation, and the key read in either order with method.
  const Case c = io::parse_case(w + "[model]\nmethod = \"lifting_line\"\n");
  EXPECT_EQ(lifting_line_sections(c), kLiftingLineDefaultSections);
  EXPECT_EQ(c.lifting_line.formulation, LiftingLineFormulation::goates_hunsaker);
  EXPECT_EQ(io::parse_case(w + "[model]\nlifting_line = \"phillips_snyder\"\nmethod = \"lifting_line\"\n")
                .lifting_line.formulation,
            LiftingLineFormulation::phillips_snyder);
}

TEST(LiftingLine, PolarTableReproducesTheLinearSectionAndIsRefusedOutsideItsRange) {
  // A polar that is the linear section 2 pi (alpha + 2 deg), tabulated every
  // 2 deg from -12 to 12: piecewise-linear interpolation of a straight line
  // is exact, so the two solutions agree to the Newton tolerance (1e-10 on CL,
  // printed-digit round-off of the table: 17 digits).
  const std::string file = "lifting_line_test_polar.csv";  // in the test's working directory
  {
    std::FILE* f = std::fopen(file.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fprintf(f, "# linear section\nalpha_deg,CL\n");
    for (int a = -12; a <= 12; a += 2) std::fprintf(f, "%d,%.17g\n", a, 2.0 * kPi * (a + 2.0) * kDeg);
    std::fclose(f);
  }
  const std::string w = "[planform]\nshape = \"trapezoid\"\nspan = 8\ntip_chord = 1\n[model]\nmethod = \"lifting_line\"\n"
                        "[lattice]\nspanwise = 30\n[flight]\nalpha_deg = 3\n";
  const Case p = io::parse_case(w + "[section]\npolar = \"" + file + "\"\n");
  const Case l = io::parse_case(w + "[section]\nzero_lift_alpha_deg = -2\n");
  const LiftingLineSolution sp = solve_lifting_line(p, operating_points(p).front());
  const LiftingLineSolution sl = solve_lifting_line(l, operating_points(l).front());
  EXPECT_NEAR(sp.loads.CL, sl.loads.CL, 1e-10);
  EXPECT_EQ(sp.record.CD_profile, 0.0) << "no CD column";
  Case high = p;
  high.flight.alpha_deg = {15.0};
  EXPECT_THROW((void)solve_lifting_line(high, operating_points(high).front()), InputError);
  std::remove(file.c_str());
}

TEST(LiftingLine, LatticeBelowTheLiftingLineByAGapClosingLikeOneOverA) {
  // Free air, rectangles: the lattice's potential lift (the suction
  // analogy's vortex lift has no counterpart in the lifting line) lies below
  // the lifting line by a gap that closes like C / A (the tip regions, about
  // a chord wide, carry a chordwise-varying load the lifting line lacks:
  // tests/unit/analytic_test.cpp, lattice vs the Glauert series). Asserted as
  // there: gap > 0 and A * gap the same at A = 6, 10, 14 to leading order
  // (below; lattice discretisation errors from Richardson, 6 x 20/40/80
  // cosine strips); C itself is printed, not prescribed.
  const double alpha = 2.0;
  std::vector<double> c, err;
  for (double A : {6.0, 10.0, 14.0}) {
    const double ll = solve(wing(PlanformKind::trapezoid, A, 1.0, 80, alpha)).loads.CL;
    const Richardson vl = refine(
        [&](int n) {
          Case v = wing(PlanformKind::trapezoid, A, 1.0, 80, alpha);
          v.method = Method::vortex_lattice;
          v.lattice = {6, n, Spacing::cosine};
          v.wake.model = WakeModel::flat;
          return solve_point(v, operating_points(v).front()).loads.CL_potential;
        },
        20);
    const double gap = 1.0 - vl.value / ll;
    c.push_back(A * gap);
    err.push_back(A * vl.error / ll);
    std::printf("rectangle A = %4.1f: lifting line %.5f, lattice (extrapolated) %.5f +- %.1e: gap %.4f, A x gap %.3f +- %.3f\n",
                A, ll, vl.value, vl.error, gap, c.back(), err.back());
    EXPECT_GT(gap, 0.0) << A;
  }
  // The gap expands as g1/A + g2/A^2 + ...: A x gap = g1 + g2/A is constant
  // only to leading order. A gap closing like 1/A^2, or not at all, would
  // change A x gap by a factor 14/6 = 2.3 over this range; asserted: within
  // 1 % of its A = 14 value (plus the discretisation errors), which leaves
  // room for the next-order term (observed 0.35 %) and excludes both.
  for (std::size_t i = 0; i + 1 < c.size(); ++i)
    EXPECT_NEAR(c[i], c.back(), 0.01 * std::fabs(c.back()) + err[i] + err.back()) << "A x gap not ~ constant";
}

TEST(Flapping, PlungingRectangularWingReproducesTheSeedsFirstRow) {
  // Seed (AIAA 2013-2921 slides), rectangular wing A = 14, mean CL 0.6269,
  // mean CDi = -0.01 (thrust balancing CDp = 0.01), pure plunging: ideal
  // propulsive efficiency 76.5 %, mean flapping-power coefficient 0.02614,
  // rms flapping rate 0.1323, fine grid N = 199, 100 time steps. Tolerance:
  // half a unit of the last printed digit.
  FlappingOptions o;  // defaults: the seed's case
  const FlappingResult r = solve_flapping(o);
  std::printf("plunge, N = 199, 100 steps: eta %.4f %%, mean CPf %.6f, p_rms %.5f, alpha_root %.4f deg, C_LA %.4f, "
              "kappa_D %.5f\n",
              100.0 * r.ideal_propulsive_efficiency, r.mean_power_coefficient, r.rms_flapping_rate,
              r.alpha_root_rad / kDeg, r.lift_amplitude, r.induced_drag_factor);
  EXPECT_NEAR(r.ideal_propulsive_efficiency, 0.765, 0.0005);
  EXPECT_NEAR(r.mean_power_coefficient, 0.02614, 0.000005);
  EXPECT_NEAR(r.rms_flapping_rate, 0.1323, 0.00005);
  // The two conditions the amplitude and root angle were solved for hold on
  // the sampled cycle (round-off of a 100-step mean, 1e-12).
  EXPECT_NEAR(r.mean_CL, 0.6269, 1e-12);
  EXPECT_NEAR(r.mean_CDi, -0.01, 1e-12);
  // The coarse grid (N = 39, 50 steps) agrees with the fine one to the
  // seed's stated 0.03 % (README: 76.47 % vs 76.50 %), within 0.1 %.
  o.fourier_terms = 39;
  o.time_steps = 50;
  const FlappingResult c = solve_flapping(o);
  EXPECT_NEAR(c.ideal_propulsive_efficiency / r.ideal_propulsive_efficiency, 1.0, 1e-3);
}

namespace {
FlappingResult flapping_row(FlappingCycle cycle, int n = 199, int m = 39, int steps = 100) {
  FlappingOptions o;
  o.cycle = cycle;
  o.fourier_terms = n;
  o.control_points = m;
  o.time_steps = steps;
  return solve_flapping(o);
}

// The seed's printed row to half a unit of its last digit, the cycle's two
// constraints to round-off, and the same C_L(t) sinusoid as the plunge row.
void expect_row(const FlappingResult& r, double eta, double cpf, double prms) {
  EXPECT_NEAR(r.ideal_propulsive_efficiency, eta, 0.0005);
  EXPECT_NEAR(r.mean_power_coefficient, cpf, 0.000005);
  EXPECT_NEAR(r.rms_flapping_rate, prms, 0.00005);
  EXPECT_NEAR(r.mean_CL, 0.6269, 1e-12);   // round-off of a 100-step mean
  EXPECT_NEAR(r.mean_CDi, -0.01, 1e-12);   // the thrust balance, solved to 1e-12 in p_hat
  const FlappingResult plunge = flapping_row(FlappingCycle::plunge);
  ASSERT_EQ(r.CL.size(), plunge.CL.size());
  for (std::size_t s = 0; s < r.CL.size(); ++s) EXPECT_NEAR(r.CL[s], plunge.CL[s], 1e-12) << s;
}
}  // namespace

TEST(Flapping, LinearWashoutReproducesTheSeedsSecondRow) {
  // Seed: linear twist with the minimum-power magnitude maintained over the
  // cycle: 91.2 %, mean CPf 0.02194, p_rms 0.1492, and the slide's
  // C_La Omega_opt / C_L = 0.3487 + C_La p / C_L. The model
  // (docs/lifting-line.md): Omega(t) minimises the wake loss per unit
  // flapping power at the given C_L(t) and p(t).
  const FlappingResult r = flapping_row(FlappingCycle::linear_washout);
  std::printf("linear washout: eta %.4f %%, mean CPf %.6f, p_rms %.5f, C_La (Omega - p) / C_L %.5f\n",
              100.0 * r.ideal_propulsive_efficiency, r.mean_power_coefficient, r.rms_flapping_rate,
              r.washout_ratio.at(0));
  expect_row(r, 0.912, 0.02194, 0.1492);
  // The slide's constant, to half a unit of its 4th decimal, at every step
  // (Omega cancels the rigid flapping term exactly: omega = psi = |2z/b|).
  for (double w : r.washout_ratio) EXPECT_NEAR(w, 0.3487, 0.00005);
  // The twist distribution is the tip washout times |2z/b|, zero at mid-span.
  for (std::size_t s = 0; s < r.time.size(); ++s) {
    EXPECT_EQ(r.twist[s].front(), 0.0);
    EXPECT_NEAR(r.twist[s].back(), r.washout[s], 1e-15);
  }
  // Coarse grid (N = 39, 50 steps) within the seed's 0.03 %.
  const FlappingResult c = flapping_row(FlappingCycle::linear_washout, 39, 19, 50);
  EXPECT_NEAR(c.ideal_propulsive_efficiency / r.ideal_propulsive_efficiency, 1.0, 3e-4);
}

TEST(Flapping, OptimumTwistReproducesTheSeedsThirdRow) {
  // Seed: the twist distribution-magnitude product minimised by BFGS over
  // (M - 1)/2 control-point values at each instant: 92.0 %, 0.02174, 0.1467.
  const FlappingResult r = flapping_row(FlappingCycle::optimum_twist);
  std::printf("optimum twist: eta %.4f %%, mean CPf %.6f, p_rms %.5f, L-BFGS iterations %d, max gradient %.1e\n",
              100.0 * r.ideal_propulsive_efficiency, r.mean_power_coefficient, r.rms_flapping_rate,
              r.optimiser_iterations, r.max_relative_gradient);
  expect_row(r, 0.920, 0.02174, 0.1467);
  // Coarse grid (M = 19, N = 39, 50 steps) within the seed's 0.03 %.
  const FlappingResult c = flapping_row(FlappingCycle::optimum_twist, 39, 19, 50);
  EXPECT_NEAR(c.ideal_propulsive_efficiency / r.ideal_propulsive_efficiency, 1.0, 3e-4);
  // 50 and 100 steps: the seed finds 5e-10 % (a smooth periodic integrand,
  // the trapezoidal rule converges geometrically); asserted 1e-10.
  const FlappingResult c100 = flapping_row(FlappingCycle::optimum_twist, 39, 19, 100);
  EXPECT_NEAR(c.ideal_propulsive_efficiency / c100.ideal_propulsive_efficiency, 1.0, 1e-10);
}

TEST(Flapping, OptimumTwistIsAMinimumOfTheLossPerBendingMoment) {
  // Independent of the optimiser's gradient: at several instants, moving any
  // control-point twist by +-1e-4 rad raises L / B on both sides, and the
  // two rises agree (no first-order term: a stationary point). The rises
  // are 1e-11 to 1e-7 here; the round-off of L / B is about 1e-16.
  FlappingOptions o;
  o.cycle = FlappingCycle::optimum_twist;
  const FlappingResult r = solve_flapping(o);
  const std::size_t nk = r.twist_z_over_b.size() - 1;
  for (std::size_t s : {std::size_t{0}, std::size_t{10}, std::size_t{25}, std::size_t{60}, std::size_t{75}}) {
    std::vector<double> x;  // the optimiser's variables: tip inwards, mid-span excluded
    for (std::size_t k = nk; k >= 1; --k) x.push_back(r.twist[s][k]);
    const auto ratio = [&](const std::vector<double>& v) {
      const FlappingInstant in = evaluate_flapping_instant(o, r.CL[s], r.flapping_rate[s], v);
      return in.loss / in.bending;
    };
    const FlappingInstant at = evaluate_flapping_instant(o, r.CL[s], r.flapping_rate[s], x);
    EXPECT_NEAR(at.CPf, r.CPf[s], 1e-15) << s;  // the evaluation is the solver's instant
    const double f0 = ratio(x);
    for (std::size_t k = 0; k < x.size(); ++k) {
      std::vector<double> xp = x, xm = x;
      xp[k] += 1e-4;
      xm[k] -= 1e-4;
      const double up = ratio(xp) - f0, down = ratio(xm) - f0;
      EXPECT_GT(up, 0.0) << "step " << s << " station " << k;
      EXPECT_GT(down, 0.0) << "step " << s << " station " << k;
      EXPECT_LT(std::fabs(up - down), 0.01 * (up + down)) << "step " << s << " station " << k;
    }
  }
}

TEST(Flapping, OptimumTwistMatchesTheClosedFormStationaryPoint) {
  // L / B is a quadratic over an affine function of the twist x, so its
  // minimum has a closed form, computed here from the instant evaluator
  // alone (independent of the optimiser and its gradient): B = b0 + b.x and
  // L = l0 + g.x + x.H x recovered by probing (exact for a quadratic up to
  // round-off); the stationary point 2 H x + g = F b with F = L / B gives
  // x = H^-1 (F b - g) / 2 and a quadratic for F. Coarse grid (N = 39,
  // M = 19: 9 twist values) to keep the probing cheap.
  FlappingOptions o;
  o.cycle = FlappingCycle::optimum_twist;
  o.fourier_terms = 39;
  o.control_points = 19;
  o.time_steps = 20;
  const FlappingResult r = solve_flapping(o);
  const int nk = static_cast<int>(r.twist_z_over_b.size()) - 1;
  double worst_f = 0.0, worst_x = 0.0;
  for (std::size_t s : {std::size_t{0}, std::size_t{3}, std::size_t{5}, std::size_t{12}, std::size_t{15}}) {
    const double cl = r.CL[s], p = r.flapping_rate[s];
    auto eval = [&](const Eigen::VectorXd& x) {
      return evaluate_flapping_instant(o, cl, p, std::vector<double>(x.data(), x.data() + x.size()));
    };
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(nk);
    const FlappingInstant e0 = eval(zero);
    Eigen::VectorXd b(nk), g(nk);
    Eigen::MatrixXd h(nk, nk);
    std::vector<FlappingInstant> ep(nk), em(nk);
    for (int i = 0; i < nk; ++i) {
      Eigen::VectorXd u = zero;
      u(i) = 1.0;
      ep[i] = eval(u);
      em[i] = eval(-u);
      b(i) = 0.5 * (ep[i].bending - em[i].bending);
      g(i) = 0.5 * (ep[i].loss - em[i].loss);
      h(i, i) = 0.5 * (ep[i].loss + em[i].loss) - e0.loss;
    }
    for (int i = 0; i < nk; ++i)
      for (int j = i + 1; j < nk; ++j) {
        Eigen::VectorXd u = zero;
        u(i) = 1.0;
        u(j) = 1.0;
        h(i, j) = h(j, i) = 0.5 * (eval(u).loss - ep[i].loss - ep[j].loss + e0.loss);
      }
    const Eigen::LDLT<Eigen::MatrixXd> hf(h);
    const Eigen::VectorXd y = hf.solve(b) / 2.0, z = hf.solve(g) / 2.0;  // x = F y - z
    // F (b0 + b.x) = l0 + g.x + x.H x with x = F y - z: a F^2 + c1 F + c0 = 0.
    const double a = b.dot(y) - y.dot(h * y), c1 = e0.bending - b.dot(z) - g.dot(y) + 2.0 * y.dot(h * z),
                 c0 = -(e0.loss - g.dot(z) + z.dot(h * z));
    const double disc = std::sqrt(c1 * c1 - 4.0 * a * c0);
    double best = 1e300;
    Eigen::VectorXd xbest;
    for (double f : {(-c1 + disc) / (2.0 * a), (-c1 - disc) / (2.0 * a)}) {
      const Eigen::VectorXd x = f * y - z;
      const FlappingInstant in = eval(x);
      if (in.bending > 0.0 && in.loss / in.bending < best) {
        best = in.loss / in.bending;
        xbest = x;
      }
    }
    ASSERT_EQ(xbest.size(), nk);
    const double fs = r.objective[s];
    worst_f = std::max(worst_f, std::fabs(fs / best - 1.0));
    for (int k = 0; k < nk; ++k) worst_x = std::max(worst_x, std::fabs(r.twist[s][nk - k] - xbest(k)));
    // The optimiser's answer is never below the closed-form minimum
    // (beyond round-off, 1e-14 relative) and is within 1e-12 of it: the
    // objective is second order in the twist error.
    EXPECT_GT(fs / best - 1.0, -1e-14) << s;
    EXPECT_LT(fs / best - 1.0, 1e-12) << s;
  }
  std::printf("optimum twist vs closed form (N = 39, M = 19): objective within %.1e, twist within %.1e rad\n",
              worst_f, worst_x);
  // The twist itself (first order in the optimiser's error): measured 6e-13
  // rad with this compiler; asserted 1e-9 rad, a margin of 1e3 for other
  // builds' round-off. The optimisation starts degrees away (the flapping
  // term cancelled, no washout), so an optimiser that stops early or
  // minimises something else misses by orders of magnitude.
  EXPECT_LT(worst_x, 1e-9);
}

TEST(Flapping, TwistingLowersThePowerDownToTheEllipticBound) {
  // The three cycles at the same C_L(t) and thrust: more freedom in the
  // twist never costs power (optimum <= linear washout <= plunge), and no
  // twist beats elliptic loading: mean C_Pf = C_Dp + mean loss >= C_Dp +
  // mean(C_L^2) / (pi A) (the loss is pi A sum n A_n^2 >= pi A A_1^2).
  const FlappingResult p = flapping_row(FlappingCycle::plunge);
  const FlappingResult l = flapping_row(FlappingCycle::linear_washout);
  const FlappingResult t = flapping_row(FlappingCycle::optimum_twist);
  EXPECT_LT(t.mean_power_coefficient, l.mean_power_coefficient);
  EXPECT_LT(l.mean_power_coefficient, p.mean_power_coefficient);
  double cl2 = 0.0;
  for (double c : t.CL) cl2 += c * c;
  cl2 /= static_cast<double>(t.CL.size());
  const double bound = 0.01 + cl2 / (std::numbers::pi * 14.0);
  std::printf("mean CPf: plunge %.6f, linear washout %.6f, optimum twist %.6f, elliptic bound %.6f\n",
              p.mean_power_coefficient, l.mean_power_coefficient, t.mean_power_coefficient, bound);
  EXPECT_GT(t.mean_power_coefficient, bound);
  // Twisting cycles refuse a lift that changes sign (the ratio L / B needs B > 0).
  FlappingOptions o;
  o.cycle = FlappingCycle::optimum_twist;
  o.mean_CL = 0.2;
  EXPECT_THROW((void)solve_flapping(o), std::invalid_argument);
}

// ---------------------------------------------------------------------------
// Swept wings (issue 27): the Goates-Hunsaker formulation converges, its root
// section is finite, it lies within a stated band of the project's lattice;
// the Phillips-Snyder formulation does neither and draws a warning.
namespace {
// A trapezoid of aspect ratio A, taper ratio, quarter-chord sweep (aft
// positive): tan(Lambda_LE) = tan(Lambda_c/4) + (1 - taper) / (4 s).
Case swept(double aspect, double taper, double sweep_c4_deg, int sections, double alpha_deg,
           LiftingLineFormulation f = LiftingLineFormulation::goates_hunsaker) {
  Case c;
  c.method = Method::lifting_line;
  c.lifting_line.formulation = f;
  c.planform.shape = PlanformKind::trapezoid;
  c.planform.root_chord = 1.0;
  c.planform.tip_chord = taper;
  c.planform.span = aspect * (1.0 + taper) / 2.0;
  const double s = c.planform.span / 2.0;
  c.planform.leading_edge_sweep_deg = {std::atan(std::tan(sweep_c4_deg * kDeg) + (1.0 - taper) / (4.0 * s)) / kDeg};
  c.lattice.spanwise = sections;
  c.flight.alpha_deg = {alpha_deg};
  return c;
}

// Local lift coefficient of the innermost right section, 2 Gamma / (V c)
// (Kutta-Joukowski per unit span, the same for both formulations).
double root_cl(const LiftingLineSolution& s) {
  const std::size_t i = s.control.size() / 2;
  return 2.0 * s.gamma(static_cast<Eigen::Index>(i)) / s.chord[i];
}

// The lattice's CL_potential and its Trefftz-plane induced drag, from its
// strips' circulation G (Gamma / (V c_root): CL_p = sum 4 G dy / S cos a):
// the trailing vortices G_{k-1} - G_k at the strip edges, the downwash at
// the strip centres, CDi = sum G w dy / S over the span (flat wake).
struct LatticeDrag {
  double CL = 0.0, CDi_trefftz = 0.0, CL_from_strips = 0.0;
};
LatticeDrag lattice(Case c, int chordwise, int spanwise) {
  c.method = Method::vortex_lattice;
  c.lattice = {chordwise, spanwise, Spacing::cosine};
  c.wake.model = WakeModel::flat;
  const PointSolution p = solve_point(c, operating_points(c).front());
  const double S = p.planform.area;
  std::vector<StripLoad> half = p.loads.strips;
  std::sort(half.begin(), half.end(), [](const StripLoad& a, const StripLoad& b) { return a.y < b.y; });
  std::vector<double> y, w, g;  // full span, left to right
  for (auto it = half.rbegin(); it != half.rend(); ++it) y.push_back(-it->y), w.push_back(it->width), g.push_back(it->circulation);
  for (const StripLoad& st : half) y.push_back(st.y), w.push_back(st.width), g.push_back(st.circulation);
  const std::size_t n = y.size();
  LatticeDrag out;
  out.CL = p.loads.CL_potential;
  const double a = c.flight.alpha_deg.front() * kDeg;
  for (std::size_t i = 0; i < n; ++i) {
    double wt = 0.0;
    for (std::size_t k = 0; k <= n; ++k) {
      const double gk = (k > 0 ? g[k - 1] : 0.0) - (k < n ? g[k] : 0.0);
      const double yk = k < n ? y[k] - 0.5 * w[k] : y[n - 1] + 0.5 * w[n - 1];
      wt += gk / (2.0 * kPi * (yk - y[i]));
    }
    out.CDi_trefftz += g[i] * wt * w[i] / S;
    out.CL_from_strips += 2.0 * g[i] * w[i] / S * std::cos(a);
  }
  return out;
}
}  // namespace

// The wings of issue 27: aft and forward sweep to 45 deg, A = 4..12, tapered
// and untapered, at alpha 5 deg (where the issue measured the
// Phillips-Snyder formulation).
constexpr double kSweptAlphaDeg = 5.0;
const std::vector<double> kSweepsDeg{-45.0, -30.0, 20.0, 30.0, 45.0};
const std::vector<double> kAspects{4.0, 8.0, 12.0};
const std::vector<double> kTapers{1.0, 0.4};

TEST(LiftingLineSwept, ConvergesWithAFiniteRootSection) {
  // The criterion: CL changes by less than 0.3 % from 80 to 160
  // sections a half. The root section's local cl (2 Gamma / V c) and the
  // Trefftz CDi must settle too: asserted to 1 % (observed <= 0.05 %); with
  // the kinked line (Phillips-Snyder) the root cl changes by a factor 2-3
  // and CDi_trefftz by 10 % and more per doubling, both ways.
  constexpr double kCLChange = 3e-3, kRootChange = 1e-2, kDragChange = 1e-2;
  for (double sw : kSweepsDeg)
    for (double A : kAspects)
      for (double t : kTapers) {
        const LiftingLineSolution s80 = solve(swept(A, t, sw, 80, kSweptAlphaDeg));
        const LiftingLineSolution s160 = solve(swept(A, t, sw, 160, kSweptAlphaDeg));
        const double dcl = s160.loads.CL / s80.loads.CL - 1.0;
        const double droot = root_cl(s160) / root_cl(s80) - 1.0;
        const double ddrag = s160.record.CDi_trefftz / s80.record.CDi_trefftz - 1.0;
        std::printf("sweep %+5.1f A %4.1f taper %.1f: CL %.5f -> %.5f (%+.1e), root cl %.4f (%+.1e), CDi_T %+.1e\n", sw,
                    A, t, s80.loads.CL, s160.loads.CL, dcl, root_cl(s160), droot, ddrag);
        EXPECT_TRUE(s160.record.converged);
        EXPECT_LT(std::fabs(dcl), kCLChange) << sw << " " << A << " " << t;
        EXPECT_LT(std::fabs(droot), kRootChange) << sw << " " << A << " " << t;
        EXPECT_LT(std::fabs(ddrag), kDragChange) << sw << " " << A << " " << t;
        // Finite and of the wing's order: a singular root goes to 0 (aft
        // sweep) or grows without bound (forward sweep).
        EXPECT_GT(root_cl(s160), 0.5 * s160.loads.CL) << sw << " " << A << " " << t;
        EXPECT_LT(root_cl(s160), 1.5 * s160.loads.CL) << sw << " " << A << " " << t;
      }
}

TEST(LiftingLineSwept, WithinTheStatedBandOfTheLattice) {
  // Lattice: 12 chordwise x 40 cosine strips, flat wake, computed now (its
  // CL_potential is within 0.2 % and its Trefftz CDi within 1.5 % of 20 x 80
  // on these wings). The lifting line lies ABOVE the lattice's potential lift:
  //  - on unswept wings by the section theory's missing chordwise loading of
  //    the tip regions, a gap ~ 0.43 / A (LatticeBelowTheLiftingLineByAGap... above);
  //  - on swept wings the blended line straightens the kinked line near each
  //    control point, so the root's "centre effect" (aft sweep: downwash
  //    unloading the root; forward sweep: upwash loading it) is only partly
  //    present: the gap grows with aft sweep (A x gap up to 0.7 at 30-45 deg)
  //    and shrinks with forward sweep (A x gap down to 0.1 at -45 deg).
  // Stated band: -0.1 / A < 1 - CL_lattice / CL_lifting_line < 0.75 / A
  // over sweep -30..45 deg, A = 4..12, taper 1 and 0.4 (observed A x gap
  // -0.01 at A = 12, -30 deg, taper 0.4, up to 0.69 at A = 12, 30 deg).
  // Span efficiency e = CL^2 / (pi A CDi_T): the lifting line's is up to
  // 11 % below the lattice's on aft-swept untapered wings (it carries more
  // load outboard, where the lattice's tip chords unload) and within 2 % of
  // it on forward-swept ones: band 0.85 < e_ll / e_lattice < 1.05.
  constexpr double kGapTimesAHigh = 0.75, kGapTimesALow = -0.1, kEfficiencyLow = 0.85, kEfficiencyHigh = 1.05;
  for (double sw : {-30.0, 0.0, 20.0, 30.0, 45.0})
    for (double A : kAspects)
      for (double t : kTapers) {
        const LiftingLineSolution ll = solve(swept(A, t, sw, 80, kSweptAlphaDeg));
        const LatticeDrag vl = lattice(swept(A, t, sw, 80, kSweptAlphaDeg), 12, 40);
        // The strip circulations carry the lattice's lift (0.4 % at this
        // resolution: CL_potential uses the near-field bound-vortex forces).
        ASSERT_NEAR(vl.CL_from_strips / vl.CL, 1.0, 1e-2) << "strip circulation units";
        const double gap = 1.0 - vl.CL / ll.loads.CL;
        const double e_ll = ll.loads.CL * ll.loads.CL / (kPi * A * ll.record.CDi_trefftz);
        const double e_vl = vl.CL * vl.CL / (kPi * A * vl.CDi_trefftz);
        std::printf("sweep %+5.1f A %4.1f taper %.1f: CL ll %.5f lattice %.5f gap %.4f (A x gap %.3f); e ll %.4f "
                    "lattice %.4f\n",
                    sw, A, t, ll.loads.CL, vl.CL, gap, A * gap, e_ll, e_vl);
        EXPECT_GT(gap, kGapTimesALow / A) << sw << " " << A << " " << t;
        EXPECT_LT(gap, kGapTimesAHigh / A) << sw << " " << A << " " << t;
        EXPECT_GT(e_ll / e_vl, kEfficiencyLow) << sw << " " << A << " " << t;
        EXPECT_LT(e_ll / e_vl, kEfficiencyHigh) << sw << " " << A << " " << t;
      }
}

TEST(LiftingLineSwept, PhillipsSnyderDoesNotConvergeAndWarns) {
  // The case: rectangle A = 8, 30 deg, alpha 5: CL -4 % a doubling
  // and the root section's cl falling towards 0. The warning names the key.
  const Case ps80 = swept(8.0, 1.0, 30.0, 80, kSweptAlphaDeg, LiftingLineFormulation::phillips_snyder);
  const Case ps160 = swept(8.0, 1.0, 30.0, 160, kSweptAlphaDeg, LiftingLineFormulation::phillips_snyder);
  const LiftingLineSolution a = solve(ps80), b = solve(ps160);
  std::printf("Phillips-Snyder A 8, 30 deg: CL %.4f -> %.4f, root cl %.4f -> %.4f\n", a.loads.CL, b.loads.CL,
              root_cl(a), root_cl(b));
  EXPECT_GT(std::fabs(b.loads.CL / a.loads.CL - 1.0), 3e-3);  // the criterion above, failed
  EXPECT_LT(root_cl(b), 0.5 * root_cl(a));                     // halves (or worse) a doubling
  auto has = [](const std::vector<std::string>& w, const std::string& what) {
    for (const auto& x : w)
      if (x.find(what) != std::string::npos) return true;
    return false;
  };
  EXPECT_TRUE(has(lifting_line_warnings(ps80), "model.lifting_line = \"phillips_snyder\""));
  EXPECT_FALSE(has(lifting_line_warnings(swept(8.0, 1.0, 30.0, 80, 5.0)), "phillips_snyder"));
  // Unswept quarter-chord line (tapered): no kink, no warning; the two
  // formulations agree there (the same lines, sections and areas; only the
  // in-plane dynamic pressure drops the induced sidewash's square, observed
  // 4e-7 relative at alpha 5): 1e-6.
  const Case straight = swept(8.0, 0.4, 0.0, 40, kSweptAlphaDeg, LiftingLineFormulation::phillips_snyder);
  EXPECT_TRUE(lifting_line_warnings(straight).empty());
  const double gh_cl = solve(swept(8.0, 0.4, 0.0, 40, kSweptAlphaDeg)).loads.CL;
  EXPECT_NEAR(solve(straight).loads.CL / gh_cl, 1.0, 1e-6);
}

TEST(LiftingLineSwept, WarnsOutsideTheVerifiedRange) {
  auto warned = [](const Case& c) {
    for (const auto& x : lifting_line_warnings(c))
      if (x.find("outside what the lifting line is verified for") != std::string::npos) return true;
    return false;
  };
  EXPECT_FALSE(warned(swept(4.0, 1.0, 45.0, 40, 5.0)));   // the corner of the verified range
  EXPECT_FALSE(warned(swept(12.0, 0.4, -45.0, 40, 5.0)));
  EXPECT_TRUE(warned(swept(3.5, 1.0, 0.0, 40, 5.0)));     // low aspect ratio
  EXPECT_TRUE(warned(swept(8.0, 1.0, 50.0, 40, 5.0)));    // strong sweep
  EXPECT_TRUE(warned(swept(8.0, 1.0, -50.0, 40, 5.0)));
  // The project's delta wing (examples/), run with the lifting line.
  Case delta = io::read_case_file(VLMFIG_SOURCE_DIR "/examples/cambered_twisted_delta.toml");
  delta.method = Method::lifting_line;
  EXPECT_TRUE(warned(delta));
  delta.method = Method::vortex_lattice;
  EXPECT_TRUE(lifting_line_warnings(delta).empty());  // the lattice is the engine for it
  // Too few sections (the warning vlmfig run printed before).
  const auto coarse = lifting_line_warnings(swept(8.0, 1.0, 0.0, 10, 5.0));
  ASSERT_EQ(coarse.size(), 1u);
  EXPECT_NE(coarse.front().find("lattice.spanwise = 10"), std::string::npos);
}

TEST(LiftingLineSwept, TheSweptPartOfTheGapIsTheBlendedCentreEffect) {
  // The explanation of the band above: the lift the blended line gains (aft
  // sweep) or loses (forward sweep) over the lattice is the root's centre
  // effect that the blend straightens away. Then a wider blend (less of the
  // kink seen) must raise CL on the aft-swept wing and lower it on the
  // forward-swept one, and a narrower blend the reverse; on an unswept wing
  // the blend changes nothing (the tangent line is the line: round-off).
  for (double sw : {30.0, -30.0, 0.0}) {
    double cl[3];
    const double blend[3] = {0.5, 1.0, 2.0};
    for (int k = 0; k < 3; ++k) {
      Case c = swept(8.0, 1.0, sw, 80, kSweptAlphaDeg);
      c.lifting_line.blending_distance = blend[k];
      cl[k] = solve(c).loads.CL;
    }
    std::printf("sweep %+5.1f: CL at blending 0.5 / 1 / 2: %.5f / %.5f / %.5f\n", sw, cl[0], cl[1], cl[2]);
    if (sw > 0.0) {
      EXPECT_LT(cl[0], cl[1]);
      EXPECT_LT(cl[1], cl[2]);
    } else if (sw < 0.0) {
      EXPECT_GT(cl[0], cl[1]);
      EXPECT_GT(cl[1], cl[2]);
    } else {
      EXPECT_NEAR(cl[0], cl[2], 1e-12);  // round-off of the same sums
    }
  }
}
