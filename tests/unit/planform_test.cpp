// Planform span/area/AR against closed forms.
#include "vlmfig/planform.hpp"

#include <numbers>

#include "test_util.hpp"

using namespace vlmfig;
using vlmfig::test::near_rel;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
// Closed forms and the GEOM formulas agree to rounding.
constexpr double kGeomTol = 1e-13;
}  // namespace

TEST(Planform, SeventyDegreeDelta) {
  Planform p;  // defaults: 70 deg delta, root chord 1
  const PlanformGeometry g = make_planform(p, Model{});
  const double t = std::tan(20.0 * kDeg);
  EXPECT_TRUE(near_rel(g.span, 2 * t, kGeomTol));
  EXPECT_TRUE(near_rel(g.area, t, kGeomTol));
  EXPECT_TRUE(near_rel(g.aspect_ratio, 4 * t, kGeomTol));
  EXPECT_TRUE(near_rel(g.mean_chord, 0.5, kGeomTol));
}

TEST(Planform, ScalesWithRootChord) {
  Planform p;
  p.root_chord = 2.5;
  const PlanformGeometry g = make_planform(p, Model{});
  // Geometry is kept in root chords; AR is scale-free.
  EXPECT_TRUE(near_rel(g.aspect_ratio, 4 * std::tan(20.0 * kDeg), kGeomTol));
}

TEST(Planform, CroppedTip) {
  Planform p;
  p.leading_edge_sweep_deg = {60.0};
  p.tip_chord = 0.2;
  const PlanformGeometry g = make_planform(p, Model{});
  const double t = std::tan(30.0 * kDeg);
  const double s = (1.0 - 0.2) * t;  // LE reaches x = 0.8 at the tip
  EXPECT_TRUE(near_rel(g.semi_span, s, kGeomTol));
  EXPECT_TRUE(near_rel(g.area, (1.0 + 0.2) * s, kGeomTol));  // trapezoid, both halves
}

TEST(Planform, NotchedTrailingEdgeDerivesNotchChord) {
  Planform p;
  p.leading_edge_sweep_deg = {60.0};
  p.trailing_edge_sweep_deg = {15.0};
  const PlanformGeometry g = make_planform(p, Model{});
  // s = tan(30)(1 + CN), CN = s tan(15) -> s = tan30 / (1 - tan30 tan15).
  const double t = std::tan(30.0 * kDeg), u = std::tan(15.0 * kDeg);
  const double s = t / (1.0 - t * u);
  EXPECT_TRUE(near_rel(g.semi_span, s, 1e-12));  // fixed-point iteration to 1e-15
  EXPECT_TRUE(near_rel(g.notch_chord, s * u, 1e-12));
  // Area: triangle to x = 1 + CN minus the notch triangle, both halves.
  EXPECT_TRUE(near_rel(g.area, 2 * (0.5 * (1 + s * u) * s - 0.5 * s * u * s), 1e-12));
  EXPECT_TRUE(near_rel(g.trailing_edge_extra(0.5 * s), 0.5 * s * u, kGeomTol));
}

TEST(Planform, InconsistentNotchIsRejected) {
  Planform p;
  p.trailing_edge_sweep_deg = {10.0};
  p.notch_chord = 0.0;
  EXPECT_THROW(make_planform(p, Model{}), std::invalid_argument);
}

TEST(Planform, CrankedLeadingEdgeAreaByShoelace) {
  Planform p;
  p.leading_edge_sweep_deg = {75.0, 60.0};
  p.leading_edge_crank_y = {0.15};
  const PlanformGeometry g = make_planform(p, Model{});
  // Polygon (half): apex, crank LE, tip, root TE.
  const double xc = 0.15 / std::tan(15.0 * kDeg);
  const double s = 0.15 + (1.0 - xc) * std::tan(30.0 * kDeg);
  EXPECT_TRUE(near_rel(g.semi_span, s, kGeomTol));
  const double xs[] = {0.0, xc, 1.0, 1.0}, ys[] = {0.0, 0.15, s, 0.0};
  double a2 = 0;
  for (int i = 0; i < 4; ++i) a2 += xs[i] * ys[(i + 1) % 4] - xs[(i + 1) % 4] * ys[i];
  EXPECT_TRUE(near_rel(g.area, std::fabs(a2), kGeomTol));  // |2 * half area| = full area
  // Legacy FOUND uses the first segment everywhere (quirk)...
  EXPECT_TRUE(near_rel(g.x_leading_edge(0.3), 0.3 / std::tan(15.0 * kDeg), kGeomTol));
  // ...the switch honours the crank.
  Model m;
  m.leading_edge_cranks_used = true;
  const PlanformGeometry h = make_planform(p, m);
  EXPECT_TRUE(near_rel(h.x_leading_edge(0.3), xc + 0.15 / std::tan(30.0 * kDeg), kGeomTol));
  EXPECT_TRUE(near_rel(h.leading_edge_angle(0.3), 30.0 * kDeg, kGeomTol));
}
