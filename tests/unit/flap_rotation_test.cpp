// Q16 Model::flap_rotation_exact: flapped points rotated about the hinge
// line (lattice.hpp deflect_flaps), against geometry derived by hand.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <span>
#include <vector>

#include "test_util.hpp"
#include "vlmfig/analysis.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/lattice.hpp"
#include "vlmfig/planform.hpp"

using namespace vlmfig;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

// Every point of a lattice (control, bound-vortex ends, TE points).
std::vector<Vec3> points(const Lattice& l) {
  std::vector<Vec3> p;
  for (std::size_t n = 0; n < l.size(); ++n) {
    p.push_back(l.control[n]);
    p.push_back(l.left[n]);
    p.push_back(l.right[n]);
  }
  p.insert(p.end(), l.te_left.begin(), l.te_left.end());
  p.insert(p.end(), l.te_right.begin(), l.te_right.end());
  return p;
}

// Distance of p from the line through a with direction d.
double line_distance(Vec3 p, Vec3 a, Vec3 d) {
  const Vec3 r = p - a;
  const Vec3 c = cross(r, d);
  return std::sqrt(dot(c, c) / dot(d, d));
}

struct Wing {
  PlanformGeometry g;
  Lattice flat;
};

Wing delta70(double dihedral_deg, int nc, int ns) {
  Planform p;
  p.dihedral_deg = dihedral_deg;
  const PlanformGeometry g = make_planform(p, Model{});
  return {g, build_lattice(g, LatticeOptions{nc, ns, Spacing::uniform})};
}

Lattice deflected(const Wing& s, const FlapInput& f, bool exact, bool dihedral) {
  Model m;
  m.flap_rotation_exact = exact;
  m.dihedral_in_geometry = dihedral;
  m.te_points_move_for_any_nchord = true;
  Lattice l = s.flat;
  deflect_flaps(l, s.g, std::span<const FlapInput>(&f, 1), m);
  return l;
}
}  // namespace

TEST(FlapRotation, RotatedPointsKeepTheirDistanceToTheHinge) {
  // Swept TE hinge, an LE flap (hinge swept along the LE), and each with
  // and without dihedral in the geometry (hinge lifted to z = y tan DI).
  for (double di : {0.0, 12.0}) {
    const Wing s = delta70(di, 8, 6);
    const double t = std::tan(di * kDeg);
    const FlapInput te{FlapEdge::trailing, 0.80, 0.0, 0.90, 0.30, 20.0 * kDeg};
    const FlapInput le{FlapEdge::leading, 0.30, 0.0, 0.95, 0.30, 25.0 * kDeg};
    for (const FlapInput& f : {te, le}) {
      Lattice base = s.flat;
      Model m;
      m.dihedral_in_geometry = di != 0.0;
      if (m.dihedral_in_geometry) apply_dihedral(base, s.g);
      const Lattice l = deflected(s, f, true, m.dihedral_in_geometry);
      const std::vector<Vec3> before = points(base), after = points(l);
      const Vec3 a{f.x1, f.y1, f.y1 * (m.dihedral_in_geometry ? t : 0.0)};
      const Vec3 d{f.x2 - f.x1, f.y2 - f.y1, (f.y2 - f.y1) * (m.dihedral_in_geometry ? t : 0.0)};
      int moved = 0;
      for (std::size_t q = 0; q < before.size(); ++q) {
        const Vec3 e = after[q] - before[q];
        if (dot(e, e) == 0.0) continue;
        ++moved;
        // Rodrigues' rotation is orthogonal: only round-off (a few ulps of
        // lengths of order 1) separates the two distances.
        EXPECT_NEAR(line_distance(after[q], a, d), line_distance(before[q], a, d), 1e-14) << q;
        // Rotated by delta: the chord of the arc is 2 r sin(delta/2).
        const double r = line_distance(before[q], a, d);
        EXPECT_NEAR(std::sqrt(dot(e, e)), 2.0 * r * std::sin(0.5 * f.deflection_rad), 1e-14) << q;
        // Flapped points go down (TE flap aft, LE flap ahead of the hinge).
        EXPECT_LT(after[q].z, before[q].z) << q;
      }
      EXPECT_GT(moved, 10) << "flap must contain lattice points";
    }
  }
}

TEST(FlapRotation, SmallDeflectionEqualsTheLegacyLoweringToSecondOrder) {
  // Without dihedral the listing lowers by DISTN sin(delta) and leaves x, y;
  // the rotation also moves the point toward the hinge by DISTN (1 - cos
  // delta): the largest difference is O(delta^2), so doubling delta from 2
  // to 4 deg multiplies it by (1 - cos 4)/(1 - cos 2) = 4.0012. Slopes: the
  // rotated flat flap is z = -tan(delta) (plan distance), dz/dx =
  // -tan(delta) cos(sweep), the listing's slope: equal to round-off.
  const Wing s = delta70(0.0, 8, 6);
  auto max_diff = [&](double deg, bool check_slopes) {
    const FlapInput f{FlapEdge::trailing, 0.80, 0.0, 0.90, 0.30, deg * kDeg};
    const Lattice ex = deflected(s, f, true, false), lg = deflected(s, f, false, false);
    const std::vector<Vec3> a = points(ex), b = points(lg);
    double m = 0.0;
    for (std::size_t q = 0; q < a.size(); ++q) {
      const Vec3 e = a[q] - b[q];
      m = std::max(m, std::sqrt(dot(e, e)));
    }
    if (check_slopes) {
      for (std::size_t n = 0; n < ex.size(); ++n) EXPECT_NEAR(ex.dzdx[n], lg.dzdx[n], 1e-15) << n;
    }
    return m;
  };
  const double d2 = max_diff(2.0, true), d4 = max_diff(4.0, true);
  std::printf("max |exact - legacy|: 2 deg %.3e, 4 deg %.3e, ratio %.4f\n", d2, d4, d4 / d2);
  EXPECT_GT(d2, 0.0);
  // The ratio is (1 - cos 4)/(1 - cos 2) up to the O(delta^4) terms of the
  // sine lowering (none here: the z displacement is the same), so 1e-9.
  EXPECT_NEAR(d4 / d2, (1.0 - std::cos(4.0 * kDeg)) / (1.0 - std::cos(2.0 * kDeg)), 1e-9);
  // Size: DISTN (1 - cos delta) with DISTN at most the 0.2 root chords from
  // the hinge (x >= 0.8) to the TE (x = 1); 1e-12 for round-off.
  EXPECT_LT(d2, 0.2 * (1.0 - std::cos(2.0 * kDeg)) + 1e-12);
}

TEST(FlapRotation, SlopeOfTheRotatedSurfaceWithDihedral) {
  // Unswept hinge x = 0.88 on the sheared dihedral surface z = y tan G.
  // Rotating the in-plane chord direction (1, 0, 0) about the hinge
  // (0, cos G, sin G) by delta gives (cos d, sin d sin G, -sin d cos G);
  // with (0, 1, tan G) the surface normal is (sin d / cos G, -cos d tan G,
  // cos d), so dz/dx at fixed y = -tan(delta)/cos(G) (derived by hand).
  const double gdeg = 15.0, delta = 10.0 * kDeg;
  const Wing s = delta70(gdeg, 5, 4);
  const FlapInput f{FlapEdge::trailing, 0.88, 0.0, 0.88, 0.3203, delta};
  const Lattice l = deflected(s, f, true, true);
  int n_flap = 0;
  for (std::size_t n = 0; n < l.size(); ++n) {
    const Vec3 c = s.flat.control[n];
    if (c.x >= 0.88 && c.y <= 0.3203) {
      ++n_flap;
      // round-off of a few operations on numbers of order 1
      EXPECT_NEAR(l.dzdx[n], -std::tan(delta) / std::cos(gdeg * kDeg), 1e-14) << n;
      // The point went down along the plane normal (0, -sin G, cos G) by
      // DISTN sin(delta): y grows by DISTN sin(delta) sin(G).
      const double distn = c.x - 0.88;
      EXPECT_NEAR(l.control[n].y - c.y, distn * std::sin(delta) * std::sin(gdeg * kDeg), 1e-14) << n;
      EXPECT_NEAR(l.control[n].x - c.x, -distn * (1.0 - std::cos(delta)), 1e-14) << n;
    } else {
      EXPECT_EQ(l.dzdx[n], 0.0) << n;
    }
  }
  EXPECT_GT(n_flap, 0);
}

TEST(FlapRotation, MeasuredEffectOnTheListedCaseAndTheFlapExample) {
  // Printed for QUIRKS.md Q16. Assertion: the exact rotation changes the
  // loads by O(delta^2) of the flap increment: 1 - cos(8.5 deg) = 1.1 % of
  // the flapped chord moves; the change in CL must be well below the flap's
  // whole increment (here: below 10 % of it).
  auto run = [](const std::string& toml) {
    const Case c = io::parse_case(toml);
    return solve_point(c, operating_points(c).at(0)).loads;
  };
  const std::string listed =
      "[planform]\nleading_edge_sweep_deg = 70.0\ndihedral_deg = -0.1\n[flight]\nalpha_deg = 24.0\n"
      "height_over_span = 0.1\n[reference]\nchord = 1.0\n";
  const std::string flap = "[[flaps]]\nedge = \"trailing\"\nhinge = [[0.88, 0.0], [0.88, 0.3203]]\ndeflection_deg = 8.5\n";
  // On the listing's lattice (Q16 is a switch of its per-point scheme).
  const std::string listing = "[model]\nflaps_in_lattice = false\n";
  const Loads clean = run(listed + listing);
  const Loads ex = run(listed + flap + listing + "flap_rotation_exact = true\n");
  const Loads lg = run(listed + flap + listing + "flap_rotation_exact = false\n");
  std::printf("listed: CL %.5f -> %.5f (exact), CM %.5f -> %.5f; flap increment dCL %.5f\n", lg.CL, ex.CL, lg.CM,
              ex.CM, lg.CL - clean.CL);
  EXPECT_LT(std::fabs(ex.CL - lg.CL), 0.1 * std::fabs(lg.CL - clean.CL));
  EXPECT_NE(ex.CL, lg.CL);
  const std::string ex_file = VLMFIG_EXAMPLES_DIR "/flap_derivatives.toml";
  for (bool exact : {false, true}) {
    Case c = io::read_case_file(ex_file);
    c.model.flaps_in_lattice = false;
    c.model.flap_rotation_exact = exact;
    const Result r = analyze(c);
    for (const PointResult& p : r.points)
      std::printf("flap_derivatives exact=%d delta %.1f: CL %.5f CM %.5f dCL/dd %.5f dCM/dd %.5f\n", exact ? 1 : 0,
                  p.point.flap_deflections_deg.at(0), p.loads.CL, p.loads.CM,
                  p.derivatives ? p.derivatives->dCL_ddelta_per_deg.at(0) : 0.0,
                  p.derivatives ? p.derivatives->dCM_ddelta_per_deg.at(0) : 0.0);
  }
}
