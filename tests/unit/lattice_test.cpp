// Lattice points and flap deflection.
#include "vlmfig/lattice.hpp"

#include <numbers>

#include "test_util.hpp"

using namespace vlmfig;
using vlmfig::test::near_rel;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
// Repeated additions (as GEOM does) drift by a few ulps.
constexpr double kPointTol = 1e-13;
}  // namespace

TEST(Lattice, UniformGeomPoints) {
  const PlanformGeometry g = make_planform(Planform{}, Model{});
  LatticeOptions o;  // 5 x 4
  const Lattice lat = build_lattice(g, o);
  ASSERT_EQ(lat.size(), 20u);
  const double t = std::tan(20.0 * kDeg);
  const double dely = t / 4.0;
  for (int i = 0; i < 4; ++i) {
    const double yc = (i + 0.5) * dely;
    const double chord = 1.0 - yc / t;
    for (int k = 0; k < 5; ++k) {
      const Vec3 cp = lat.control[lat.index(k, i)];
      EXPECT_TRUE(near_rel(cp.y, yc, kPointTol));
      EXPECT_TRUE(near_rel(cp.x, yc / t + (k + 0.75) * chord / 5.0, kPointTol));
      const Vec3 l = lat.left[lat.index(k, i)];
      EXPECT_TRUE(near_rel(l.x, i * dely / t + (k + 0.25) * (1.0 - i * dely / t) / 5.0, kPointTol, 1e-15));
    }
    EXPECT_TRUE(near_rel(lat.te_left[static_cast<std::size_t>(i)].x, 1.0, kPointTol));
  }
}

TEST(Lattice, CosineSpacingCoversTheSpan) {
  const PlanformGeometry g = make_planform(Planform{}, Model{});
  LatticeOptions o;
  o.spacing = Spacing::cosine;
  o.chordwise = 8;
  o.spanwise = 7;
  const Lattice lat = build_lattice(g, o);
  double sum = 0;
  for (double w : lat.strip_width) sum += w;
  EXPECT_TRUE(near_rel(sum, g.semi_span, kPointTol));
  // Tip strips are narrower than root strips (sine clustering).
  EXPECT_LT(lat.strip_width.back(), lat.strip_width.front());
  // First chordwise CP at 3/4 of the first cosine panel: xi1 = (1 - cos(pi/8))/2.
  const double xi1 = 0.5 * (1 - std::cos(std::numbers::pi / 8));
  const double yc = lat.strip_y[0];
  const double chord = 1.0 - yc / std::tan(20.0 * kDeg);
  EXPECT_TRUE(near_rel(lat.control[0].x, yc / std::tan(20.0 * kDeg) + 0.75 * xi1 * chord, kPointTol));
}

TEST(Lattice, TrailingEdgeFlapLowersAftPointsAndSlopes) {
  Planform p;
  p.dihedral_deg = -0.1;
  const PlanformGeometry g = make_planform(p, Model{});
  Lattice lat = build_lattice(g, LatticeOptions{});
  const double d = 8.5 * kDeg;
  const FlapInput f{FlapEdge::trailing, 0.88, 0.0, 0.88, 0.3203, d};
  deflect_flaps(lat, g, std::span<const FlapInput>(&f, 1), Model{});
  for (std::size_t id = 0; id < lat.size(); ++id) {
    const Vec3 cp = lat.control[id];
    if (cp.x >= 0.88 && cp.y <= 0.3203) {
      // PERPTE: z = -(x - 0.88) cos(DI) sin(delta); DZDX = -tan(delta) cos(0).
      EXPECT_TRUE(near_rel(cp.z, -(cp.x - 0.88) * std::cos(-0.1 * kDeg) * std::sin(d), 1e-12));
      EXPECT_TRUE(near_rel(lat.dzdx[id], -std::tan(d), 1e-15));
    } else {
      EXPECT_EQ(cp.z, 0.0);
      EXPECT_EQ(lat.dzdx[id], 0.0);
    }
  }
  // NCHORD = 5: the TE points are moved (K == 5 in FLAPTE).
  EXPECT_LT(lat.te_left[0].z, 0.0);
}

TEST(Lattice, LegacyTrailingEdgePointsMoveOnlyAtK5) {
  const PlanformGeometry g = make_planform(Planform{}, Model{});
  LatticeOptions o;
  o.chordwise = 4;
  const FlapInput f{FlapEdge::trailing, 0.8, 0.0, 0.8, 0.3, 10.0 * kDeg};
  Lattice a = build_lattice(g, o);
  deflect_flaps(a, g, std::span<const FlapInput>(&f, 1), Model{});
  EXPECT_EQ(a.te_left[0].z, 0.0);  // quirk: NCHORD < 5 never moves them
  Model m;
  m.te_points_move_for_any_nchord = true;
  Lattice b = build_lattice(g, o);
  deflect_flaps(b, g, std::span<const FlapInput>(&f, 1), m);
  EXPECT_TRUE(near_rel(b.te_left[0].z, -(1.0 - 0.8) * std::sin(10.0 * kDeg), 1e-12));
}

TEST(Lattice, LeadingEdgeFlapRaisesSlopeAhead) {
  const PlanformGeometry g = make_planform(Planform{}, Model{});
  LatticeOptions o;
  o.chordwise = 6;
  Lattice lat = build_lattice(g, o);
  const double d = 10.0 * kDeg;
  const FlapInput f{FlapEdge::leading, 0.3, 0.0, 1.0, 0.3, d};
  deflect_flaps(lat, g, std::span<const FlapInput>(&f, 1), Model{});
  const double tan_f = 0.7 / 0.3, cos_f = std::cos(std::atan(tan_f));
  int flapped = 0;
  for (std::size_t id = 0; id < lat.size(); ++id) {
    const Vec3 cp = lat.control[id];
    const double hinge_x = 0.3 + cp.y * tan_f;
    if (cp.x < hinge_x - 1e-9) {
      ++flapped;
      // PERPLE: DZDX += tan(delta) cos(FANG); z lowered by distance * sin(delta).
      EXPECT_TRUE(near_rel(lat.dzdx[id], std::tan(d) * cos_f, 1e-14));
      const double dist = (hinge_x - cp.x) * cos_f;  // plan distance to the hinge line
      EXPECT_TRUE(near_rel(cp.z, -dist * std::sin(d), 1e-12));
    } else if (cp.x > hinge_x + 1e-9) {
      EXPECT_EQ(lat.dzdx[id], 0.0);
    }
  }
  EXPECT_GT(flapped, 0);
}
