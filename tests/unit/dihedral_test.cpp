// Q17 Model::dihedral_in_geometry: z += |y| tan(DI) in the lattice, the
// images and the ground-height check; against an independent horseshoe
// solver (horseshoe_emulation.hpp) and hand-derived geometry.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <string>

#include "horseshoe_emulation.hpp"
#include "test_util.hpp"
#include "vlmfig/analysis.hpp"
#include "vlmfig/io/toml_reader.hpp"

using namespace vlmfig;
using vlmfig::test::Horseshoe;
using vlmfig::test::System;

namespace {
constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

std::string delta_case(double dihedral_deg, const std::string& flight, const std::string& model = "") {
  std::ostringstream s;
  s.precision(17);
  s << "[planform]\nleading_edge_sweep_deg = 70.0\ndihedral_deg = " << dihedral_deg
    << "\n[lattice]\nchordwise = 6\nspanwise = 6\nspacing = \"uniform\"\n[wake]\nmodel = \"flat\"\n[flight]\n" << flight << "\n";
  if (!model.empty()) s << "[model]\n" << model << "\n";
  return s.str();
}

PointSolution run(const std::string& toml) {
  const Case c = io::parse_case(toml);
  return solve_point(c, operating_points(c).at(0));
}

// The sheared dihedral wing of vlmfig's uniform nc x ns lattice, both
// halves explicitly (no symmetry image), flat wake along the free stream:
// legs along the strip edges to the TE, then semi-infinite along V.
// Returns Gamma in vlmfig's order (k + nc * i) for the starboard half
// followed by the port half.
Eigen::VectorXd emulate_full_span(double di_deg, double alpha_deg, int nc, int ns) {
  const double a = alpha_deg * kDeg, t = std::tan(di_deg * kDeg);
  const double s = std::tan(20.0 * kDeg);
  const Vec3 v{std::cos(a), 0.0, std::sin(a)};
  auto pt = [&](double x, double y) { return Vec3{x, y, std::fabs(y) * t}; };
  auto x_at = [&](double y, double f) {
    const double xl = std::fabs(y) / s;
    return xl + (1.0 - xl) * f;
  };
  System sys;
  for (int side : {1, -1}) {
    for (int i = 0; i < ns; ++i) {
      const double y0 = side * s * i / ns, y1 = side * s * (i + 1) / ns;
      // Bound vortices run along +y (lifting for Gamma > 0): the port half
      // runs from its outer to its inner edge.
      const double yl = side > 0 ? y0 : y1, yr = side > 0 ? y1 : y0, yc = 0.5 * (y0 + y1);
      for (int k = 0; k < nc; ++k) {
        auto fb = [&](int m) { return m == nc ? 1.0 : (m + 0.25) / nc; };
        Horseshoe h;
        for (int m = nc; m > k; --m) h.p.push_back(pt(x_at(yl, fb(m)), yl));
        h.bound = h.p.size();
        for (int m = k; m <= nc; ++m) h.p.push_back(pt(x_at(yr, fb(m)), yr));
        h.p.insert(h.p.begin() + static_cast<std::ptrdiff_t>(h.bound), pt(x_at(yl, fb(k)), yl));
        h.din = h.dout = v;
        sys.shoes.push_back(h);
        sys.control.push_back(pt(x_at(yc, (k + 0.75) / nc), yc));
        // Normal of the panel from its geometry: chordwise (1, 0, 0) x
        // spanwise edge (B - A), normalised (upward).
        const Vec3 e = h.p[h.bound + 1] - h.p[h.bound];
        const Vec3 n = cross(Vec3{1.0, 0.0, 0.0}, e);
        sys.normal.push_back((1.0 / std::sqrt(dot(n, n))) * n);
      }
    }
  }
  return vlmfig::test::solve(sys, v);
}
}  // namespace

TEST(Dihedral, LatticeIsRaisedByYTanGamma) {
  const PointSolution p = run(delta_case(8.0, "alpha_deg = 10.0"));
  const double t = std::tan(8.0 * kDeg);
  for (std::size_t n = 0; n < p.lattice.size(); ++n) {
    // one multiplication of numbers of order 1
    EXPECT_NEAR(p.lattice.control[n].z, p.lattice.control[n].y * t, 1e-15);
    EXPECT_NEAR(p.lattice.left[n].z, p.lattice.left[n].y * t, 1e-15);
  }
  const PointSolution q = run(delta_case(8.0, "alpha_deg = 10.0", "dihedral_in_geometry = false"));
  for (const Vec3& c : q.lattice.control) EXPECT_EQ(c.z, 0.0);
}

TEST(Dihedral, FreeAirMatchesAnIndependentFullSpanLatticeAndIsMirrorSymmetric) {
  // vlmfig solves the starboard half with the y -> -y image; the emulation
  // builds both halves of the sheared wing explicitly with normals from the
  // panel geometry. Same discrete problem: Gamma agrees to the round-off
  // of a 72 x 72 solve (1e-11 of the largest Gamma), and the port half
  // equals the starboard half (mirror symmetry of the loads).
  constexpr int nc = 6, ns = 6;
  for (double di : {10.0, -10.0}) {
    const PointSolution p = run(delta_case(di, "alpha_deg = 10.0"));
    const Eigen::VectorXd e = emulate_full_span(di, 10.0, nc, ns);
    const double scale = e.cwiseAbs().maxCoeff();
    for (Eigen::Index q = 0; q < nc * ns; ++q) {
      EXPECT_NEAR(p.gamma(q), e(q), 1e-11 * scale) << di << " " << q;
      EXPECT_NEAR(e(q + nc * ns), e(q), 1e-11 * scale) << di << " " << q;
    }
  }
}

TEST(Dihedral, SlenderWingLiftIsNearlyIndependentOfTheShearedDihedral) {
  // Derivation (leading order, interaction of the two halves neglected):
  // each half of the sheared wing is a flat plate tilted by G with its
  // in-plane span stretched by 1/cos G (plan positions are kept): area
  // S/cos G, in-plane aspect ratio A/cos G. The normal onset flow is
  // a cos G, the normal force acts on the tilted plate and its vertical part
  // is cos G of it. A rotated wing (in-plane span kept) loses cos^2 G; for
  // the sheared one, slender theory (CN_alpha = pi A'/2) gives
  //   CL = (pi A / (2 cos G)) (a cos G) (1 / cos G) cos G = pi A a / 2,
  // i.e. no change to leading order (A = 1.456 is nearly slender). Asserted:
  // |CL(G)/CL(0) - 1| is below half of the rotated wing's 1 - cos^2 G, at
  // G = 10 and 20 deg and for anhedral; the remaining change (measured
  // +1.0 %/-0.7 % at +-10 deg, odd in G) comes from the halves'
  // interaction and the free-stream wake at alpha 10 deg. The derivation
  // takes the normal force as Gamma cos a per unit span (eq. 2.25), so the
  // check uses that force (potential_force_near_field = false): with the
  // full Kutta-Joukowski force the halves' sidewash also enters the force
  // (Q20), a term the leading-order derivation does not hold.
  auto cl = [&](double di) {
    Case c = io::parse_case(delta_case(di, "alpha_deg = 10.0"));
    c.model.potential_force_near_field = false;
    return solve_point(c, operating_points(c).at(0)).loads.CL_potential;
  };
  const double c0 = cl(0.0);
  for (double g : {10.0, -10.0, 20.0}) {
    const double r = cl(g) / c0, rotated = std::pow(std::cos(g * kDeg), 2);
    std::printf("G %5.1f: CLp(G)/CLp(0) = %.5f (rotated-wing cos^2 G = %.5f)\n", g, r, rotated);
    EXPECT_LT(std::fabs(r - 1.0), 0.5 * (1.0 - rotated)) << g;
  }
}

TEST(Dihedral, GroundHeightCheckUsesTheDroopedOrRaisedTips) {
  // Anhedral 10 deg: the tip TE is s tan 10 below the root TE; at alpha 5
  // its height above the ground is h - s tan(10) cos(5), so the minimum
  // h/b is tan(10) cos(5) / 2 = 0.08783 (b = 2 s).
  const std::string flight = "alpha_deg = 5.0\nheight_over_span = 0.05";
  try {
    (void)run(delta_case(-10.0, flight));
    ADD_FAILURE() << "anhedral tips below the ground must be refused";
  } catch (const InputError& e) {
    const std::string m = e.what();
    const std::size_t at = m.rfind("is ");
    ASSERT_NE(at, std::string::npos) << m;
    // printed with 6 significant digits
    EXPECT_NEAR(std::stod(m.substr(at + 3)), std::tan(10 * kDeg) * std::cos(5 * kDeg) / 2.0, 1e-5) << m;
    EXPECT_NE(m.find("flight.height_over_span"), std::string::npos) << m;
  }
  // Normals-only dihedral (the listing): the geometry stays at z = 0.
  EXPECT_NO_THROW((void)run(delta_case(-10.0, flight, "dihedral_in_geometry = false")));
  // Raised tips (dihedral 10 deg) are farther from the ground: a smaller
  // ground-effect increment than with the dihedral in the normals only.
  auto increment = [&](const std::string& model) {
    const double ge = run(delta_case(10.0, "alpha_deg = 10.0\nheight_over_span = 0.2", model)).loads.CL_potential;
    const double fa = run(delta_case(10.0, "alpha_deg = 10.0", model)).loads.CL_potential;
    return ge / fa - 1.0;
  };
  const double geo = increment(""), normals = increment("dihedral_in_geometry = false");
  std::printf("h/b 0.2, dihedral 10 deg: CLp increment %.4f (geometry) vs %.4f (normals only)\n", geo, normals);
  EXPECT_LT(geo, normals);
}
