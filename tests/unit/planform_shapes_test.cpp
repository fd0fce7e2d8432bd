// [planform] shape = "trapezoid" | "elliptic": geometry against closed forms,
// the lattice of a trapezoid with tip_chord = root_chord against a rectangle
// built by hand, the rectangular wing's Kp through the whole pipeline against
// Lamar & Gloss TN D-7921 Table III, and the refusals of bad combinations.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>
#include <string>

#include "test_util.hpp"
#include "vlmfig/analysis.hpp"
#include "vlmfig/io/namelist.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/lattice.hpp"
#include "vlmfig/planform.hpp"

using namespace vlmfig;
using vlmfig::test::near_rel;

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
// Closed forms evaluated two ways (a few operations on O(1) numbers).
constexpr double kGeomTol = 1e-13;

Planform trapezoid(double span, double root, double tip, double sweep_deg = 0.0) {
  Planform p;
  p.shape = PlanformKind::trapezoid;
  p.span = span;
  p.root_chord = root;
  p.tip_chord = tip;
  p.leading_edge_sweep_deg = {sweep_deg};
  return p;
}

Planform elliptic(double span, double root) {
  Planform p;
  p.shape = PlanformKind::elliptic;
  p.span = span;
  p.root_chord = root;
  return p;
}

std::string first_error(const std::string& toml) {
  try {
    (void)io::parse_case(toml);
  } catch (const io::CaseError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(PlanformShapes, TrapezoidAreaSpanAndEdges) {
  // A = 8 tapered wing, taper 0.4, 30 deg leading-edge sweep, root chord 2.
  const Planform p = trapezoid(11.2, 2.0, 0.8, 30.0);
  const PlanformGeometry g = make_planform(p, Model{});
  const double s = 11.2 / 2.0 / 2.0;  // semi-span in root chords
  EXPECT_TRUE(near_rel(g.span, 2.0 * s, kGeomTol));
  EXPECT_TRUE(near_rel(g.area, 2.0 * s * (1.0 + 0.4) / 2.0, kGeomTol));  // two trapezoids
  EXPECT_TRUE(near_rel(g.aspect_ratio, 2.0 * 11.2 / (2.0 + 0.8), kGeomTol));
  const double t = std::tan(30.0 * kDeg);
  for (double y : {0.0, 0.3 * s, s}) {
    EXPECT_TRUE(near_rel(g.x_leading_edge(y), y * t, kGeomTol, 1e-15));
    EXPECT_TRUE(near_rel(g.chord(y), 1.0 - 0.6 * y / s, kGeomTol));
    EXPECT_NEAR(g.leading_edge_angle(y), 60.0 * kDeg, 1e-15);
  }
  EXPECT_NEAR(1.0 + g.trailing_edge_extra(0.0), 1.0, 1e-15) << "root trailing edge at x = 1";
}

TEST(PlanformShapes, EllipticAreaAndStraightQuarterChordLine) {
  const Planform p = elliptic(10.0, 1.5);
  const PlanformGeometry g = make_planform(p, Model{});
  const double s = 5.0 / 1.5;
  EXPECT_TRUE(near_rel(g.area, kPi * 2.0 * s / 4.0, kGeomTol));
  EXPECT_TRUE(near_rel(g.aspect_ratio, 4.0 * 10.0 / (kPi * 1.5), kGeomTol));
  for (double eta : {0.0, 0.2, 0.7, 0.99, 1.0}) {
    const double y = eta * s, c = std::sqrt(1.0 - eta * eta);
    EXPECT_NEAR(g.chord(y), c, 1e-14) << eta;
    EXPECT_NEAR(g.x_leading_edge(y) + 0.25 * g.chord(y), 0.25, 1e-15) << "quarter-chord line x = 1/4, eta " << eta;
  }
  // Leading-edge angle from the x axis: 90 deg at the root, 0 at the tip,
  // and the tangent of the edge elsewhere (central difference, h = 1e-6:
  // truncation h^2 x''' ~ 1e-11 at eta = 0.5).
  EXPECT_NEAR(g.leading_edge_angle(0.0), 0.5 * kPi, 1e-15);
  EXPECT_NEAR(g.leading_edge_angle(s), 0.0, 1e-15);
  const double y = 0.5 * s, h = 1e-6;
  const double slope = (g.x_leading_edge(y + h) - g.x_leading_edge(y - h)) / (2.0 * h);
  EXPECT_NEAR(g.leading_edge_angle(y), std::atan2(1.0, slope), 1e-8);
}

TEST(PlanformShapes, TrapezoidWithTipEqualRootIsTheRectangle) {
  // The library's lattice of the rectangle (uniform spacing: GEOM's repeated
  // additions) against the rectangle laid out by hand: strips of width
  // s / ns, bound vortices at the panel quarter chord, control points at the
  // three-quarter chord, trailing edge at x = 1. Round-off of the repeated
  // additions: ns additions of O(1), 1e-13.
  const double aspect = 7.0;
  const Planform p = trapezoid(aspect, 1.0, 1.0);
  const PlanformGeometry g = make_planform(p, Model{});
  EXPECT_TRUE(near_rel(g.aspect_ratio, aspect, kGeomTol));
  EXPECT_TRUE(near_rel(g.area, aspect, kGeomTol));
  LatticeOptions o;
  o.chordwise = 4;
  o.spanwise = 9;
  const Lattice lat = build_lattice(g, o);
  const double s = aspect / 2.0, dy = s / 9.0;
  for (int i = 0; i < 9; ++i)
    for (int k = 0; k < 4; ++k) {
      const std::size_t q = lat.index(k, i);
      const double x0 = k / 4.0;
      EXPECT_NEAR(lat.control[q].x, x0 + 0.75 / 4.0, 1e-13);
      EXPECT_NEAR(lat.control[q].y, (i + 0.5) * dy, 1e-13);
      EXPECT_NEAR(lat.left[q].x, x0 + 0.25 / 4.0, 1e-13);
      EXPECT_NEAR(lat.right[q].x, x0 + 0.25 / 4.0, 1e-13);
      EXPECT_NEAR(lat.left[q].y, i * dy, 1e-13);
      EXPECT_NEAR(lat.right[q].y, (i + 1) * dy, 1e-13);
      EXPECT_NEAR(lat.te_left[static_cast<std::size_t>(i)].x, 1.0, 1e-13);
      EXPECT_NEAR(lat.te_right[static_cast<std::size_t>(i)].x, 1.0, 1e-13);
    }
  // The same through the TOML reader.
  const Case c = io::parse_case("[planform]\nshape = \"trapezoid\"\nspan = 7\nroot_chord = 1\ntip_chord = 1\n");
  const PlanformGeometry g2 = make_planform(c.planform, c.model);
  EXPECT_EQ(g2.shape, PlanformKind::trapezoid);
  EXPECT_TRUE(near_rel(g2.aspect_ratio, aspect, kGeomTol));
  EXPECT_NEAR(g2.x_leading_edge(2.0), 0.0, 1e-15) << "leading_edge_sweep_deg defaults to 0 for a trapezoid";
}

TEST(PlanformShapes, RectangularWingKpThroughThePipelineAgainstLamarGlossTableIII) {
  // Kp of flat rectangular wings, A <= 1, from the full pipeline (planform
  // shape = "trapezoid" with tip_chord = root_chord, the library's lattice,
  // solver and loads; flat wake; alpha = 1 deg) against TN D-7921 Table III
  // (column m1, TR R-428's continuous-loading method; validation_data).
  // Tolerance: the data set's stated uncertainty (0.05 %, the printed
  // digits) + this lattice's discretisation error (Richardson estimate from
  // 4 x 16 / 32 / 64 cosine lattices) + 0.5 % for R-428's own truncation
  // (as in analytic_test) + 0.1 % for the finite alpha (the near-field loads
  // use sin a, cos a: O(a^2) = 3e-4 at 1 deg).
  constexpr double kStatedRel = 0.0005, kMethodRel = 0.005, kAlphaRel = 0.001;
  std::map<double, double> table;
  {
    std::ifstream in(VLMFIG_EXAMPLES_DIR "/../validation_data/lamar_gloss_tnd7921_table3/rectangular_Kp_Kv.csv");
    std::string line;
    bool header = true;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      if (header) {
        header = false;
        continue;
      }
      std::stringstream ss(line);
      std::string a, kp;
      std::getline(ss, a, ',');
      std::getline(ss, kp, ',');
      table[std::stod(a)] = std::stod(kp);
    }
  }
  ASSERT_EQ(table.size(), 6u);
  auto kp_of = [](double aspect, int ns) {
    Case c;
    c.planform = trapezoid(aspect, 1.0, 1.0);
    c.lattice.chordwise = 4;
    c.lattice.spanwise = ns;
    c.lattice.spacing = Spacing::cosine;
    c.wake.model = WakeModel::flat;
    c.flight.alpha_deg = {1.0};
    const PointSolution s = solve_point(c, operating_points(c).front());
    return s.loads.Kp;
  };
  for (const auto& [A, kp] : table) {
    if (A < 0.2 && A != 0.05) continue;  // 0.1 adds nothing between 0.05 and 0.2
    const double f1 = kp_of(A, 16), f2 = kp_of(A, 32), f3 = kp_of(A, 64);
    ASSERT_LT(std::fabs(f2 - f3), std::fabs(f1 - f2)) << "lattice sequence does not converge at A = " << A;
    const double order = std::log2(std::fabs((f1 - f2) / (f2 - f3)));
    const double value = f3 + (f3 - f2) / (std::pow(2.0, order) - 1.0);
    const double tol = kStatedRel + std::fabs(f3 - value) / kp + kMethodRel + kAlphaRel;
    std::printf("A = %.2f: pipeline 4 x 64 %.5f, extrapolated %.5f (order %.2f), TN D-7921 %.5f: %+.3f %% (tol %.3f %%)\n",
                A, f3, value, order, kp, 100.0 * (value / kp - 1.0), 100.0 * tol);
    EXPECT_NEAR(value / kp, 1.0, tol) << "A = " << A;
  }
}

TEST(PlanformShapes, BadCombinationsAreRefusedWithKeyValueAndRule) {
  const std::string t = "[planform]\nshape = \"trapezoid\"\n";
  EXPECT_EQ(first_error("[planform]\nshape = \"rect\"\n"),
            "planform.shape = \"rect\": must be \"delta\", \"trapezoid\" or \"elliptic\"");
  EXPECT_NE(first_error(t + "span = 8\nroot_chord = 1\n").find("planform.tip_chord: is required"), std::string::npos);
  EXPECT_NE(first_error(t + "tip_chord = 1\n").find("planform.span: is required"), std::string::npos);
  EXPECT_NE(first_error(t + "span = 8\ntip_chord = 1\nnotch_chord = 0.1\n")
                .find("planform.notch_chord = 0.1: is not a key of shape = \"trapezoid\""),
            std::string::npos);
  EXPECT_NE(first_error(t + "span = -2\ntip_chord = 1\n").find("planform.span = -2: must be finite and > 0"),
            std::string::npos);
  EXPECT_NE(first_error(t + "span = 8\ntip_chord = -0.5\n").find("planform.tip_chord = -0.5: must be finite and >= 0"),
            std::string::npos);
  EXPECT_NE(first_error(t + "span = 8\ntip_chord = 1\nleading_edge_sweep_deg = 90\n")
                .find("planform.leading_edge_sweep_deg = 90: must be within (-90, 90)"),
            std::string::npos);
  EXPECT_NE(first_error(t + "span = 8\ntip_chord = 1\nleading_edge_sweep_deg = [10, 20]\n")
                .find("planform.leading_edge_sweep_deg = [10, 20]: needs exactly one value"),
            std::string::npos);
  EXPECT_NE(first_error("[planform]\nshape = \"elliptic\"\nspan = 8\ntip_chord = 0.2\n")
                .find("planform.tip_chord = 0.2: is not a key of shape = \"elliptic\""),
            std::string::npos);
  EXPECT_NE(first_error("[planform]\nspan = 8\n").find("planform.span = 8: is not a key of shape = \"delta\""),
            std::string::npos);
  // Through validate() (the C++ API): a delta-only key on a trapezoid.
  Case c;
  c.planform = trapezoid(8.0, 1.0, 1.0);
  c.planform.leading_edge_crank_y = {1.0};
  const auto issues = validate(c);
  ASSERT_FALSE(issues.empty());
  EXPECT_EQ(issues.front().key, "planform.leading_edge_crank_y");
  // A flap hinge off the rectangle (x = 1.2 behind the trailing edge).
  Case f;
  f.planform = trapezoid(8.0, 1.0, 1.0);
  f.flaps.push_back({FlapEdge::trailing, {{{0.75, 0.0}, {1.2, 2.0}}}, {10.0}});
  const auto fi = validate(f);
  ASSERT_FALSE(fi.empty());
  EXPECT_EQ(fi.front().key, "flaps[0].hinge[1]");
}

TEST(PlanformShapes, FortranPortRefusesTheNewShapes) {
  // The 1990 program has only the delta family.
  Case c;
  c.model = model_preset(Variant::legacy);
  EXPECT_TRUE(io::fortran_port_issues(c).empty());
  c.planform = trapezoid(8.0, 1.0, 1.0);
  const auto issues = io::fortran_port_issues(c);
  ASSERT_FALSE(issues.empty());
  EXPECT_EQ(describe(issues.front()),
            "planform.shape = \"trapezoid\": the Fortran port has the 1990 delta-family planform only (shape = \"delta\")");
}
