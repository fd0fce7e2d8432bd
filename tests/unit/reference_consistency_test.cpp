// Issue 12: the reference variant's force model checked against symmetry,
// a theorem of thin-wing theory and an independent hand-built sum.
//
//  * Antisymmetry in alpha: a flat wing in free air at -alpha is the mirror
//    image (z -> -z) of the wing at +alpha, so CL, CL_p, CL_v, CM, CM_p,
//    CM_v change sign and Kp, Kv do not (Kv = CL_v / (sin a |sin a| cos a)).
//  * Leading-edge suction: on a flat plate the pressure acts normal to the
//    surface, so the whole in-plane (chordwise) force is the edge suction.
//    The suction read from the leading-edge singularity (loads.hpp) and the
//    chordwise Kutta-Joukowski force of the bound vortices are two
//    independent evaluations of it and must converge to each other.
//  * One force per bound vortex: N and T of every strip equal those of an
//    independent horseshoe solver built from the public kernels
//    (horseshoe_emulation.hpp), free air and ground effect.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "horseshoe_emulation.hpp"
#include "test_util.hpp"
#include "vlmfig/analysis.hpp"
#include "vlmfig/io/toml_reader.hpp"

using namespace vlmfig;

namespace {
constexpr double kPi = std::numbers::pi;

Case flat_delta(int nc, int ns, const std::string& spacing, const std::string& wake) {
  return io::parse_case("[planform]\nleading_edge_sweep_deg = 70.0\n[lattice]\nchordwise = " + std::to_string(nc) +
                        "\nspanwise = " + std::to_string(ns) + "\nspacing = \"" + spacing + "\"\n[wake]\n" + wake +
                        "\n[flight]\nalpha_deg = [10.0]\n");
}

Loads loads_at(const Case& c, double alpha_deg, std::optional<double> h = std::nullopt) {
  OperatingPoint op;
  op.alpha_deg = alpha_deg;
  op.height_over_span = h;
  return solve_point(c, op).loads;
}
}  // namespace

// Mirror symmetry z -> -z is exact in IEEE arithmetic (a negation is exact
// and the influence matrix of the mirrored wake is the same), so the only
// asymmetry allowed is a reordered sum: 1e-12 of the coefficient (floor
// 1e-14). The legacy vortex lift (Q22) fails this at CL_v by 2 CL_v.
TEST(ReferenceConsistency, EveryCoefficientAntisymmetricInAlpha) {
  constexpr double kRel = 1e-12, kAbs = 1e-14;
  for (const std::string wake : {"model = \"flat\"", "model = \"relaxed\""}) {
    const Case c = flat_delta(8, 8, "uniform", wake);
    for (double a : {4.0, 12.0, 25.0}) {
      const Loads p = loads_at(c, a), n = loads_at(c, -a);
      const std::string where = wake + ", alpha " + std::to_string(a);
      EXPECT_TRUE(test::near_rel(n.CL, -p.CL, kRel, kAbs)) << where << " CL";
      EXPECT_TRUE(test::near_rel(n.CL_potential, -p.CL_potential, kRel, kAbs)) << where << " CL_p";
      EXPECT_TRUE(test::near_rel(n.CL_vortex, -p.CL_vortex, kRel, kAbs)) << where << " CL_v";
      EXPECT_TRUE(test::near_rel(n.CM, -p.CM, kRel, kAbs)) << where << " CM";
      EXPECT_TRUE(test::near_rel(n.CM_potential, -p.CM_potential, kRel, kAbs)) << where << " CM_p";
      EXPECT_TRUE(test::near_rel(n.CM_vortex, -p.CM_vortex, kRel, kAbs)) << where << " CM_v";
      EXPECT_TRUE(test::near_rel(n.Kp, p.Kp, kRel, kAbs)) << where << " Kp";
      EXPECT_TRUE(test::near_rel(n.Kv, p.Kv, kRel, kAbs)) << where << " Kv";
      EXPECT_TRUE(test::near_rel(n.CT_potential, p.CT_potential, kRel, kAbs)) << where << " CT (thrust is even)";
      // Not a trivial zero: the vortex lift is a real part of the lift.
      EXPECT_GT(p.CL_vortex, 0.1 * p.CL_potential) << where;
    }
  }
}

// The streamwise suction of a strip is Cs sin(XWEE) (Cs the vortex normal
// force per unit span, XWEE = 20 deg the angle of the 70 deg leading edge
// from the x axis), so C_T(suction) = CL_v sin(20 deg) / cos(alpha). The
// two evaluations converge to the same force, each with its own
// discretisation error; for these first-order (or slower) estimates the
// error of the finer lattice is bounded by its change from the coarser one,
// times Roache's safety factor 1.25 (the two-lattice GCI with p = 1). So
// on 24 x 24 the two must agree within the sum of their changes from
// 12 x 12 (times 1.25). A wrong factor in the suction (cos(Lambda) = 0.34
// missing, or the 2-D plate's normalisation) would be a 100 % difference.
TEST(ReferenceConsistency, LeadingEdgeSuctionIsTheChordwiseForceOfAFlatPlate) {
  const double a = 10.0 * kPi / 180.0;
  double suction[2], kj[2];
  for (int i = 0; i < 2; ++i) {
    const int n = i == 0 ? 12 : 24;
    const Case c = flat_delta(n, n, "uniform", "model = \"flat\"");
    const Loads l = loads_at(c, 10.0);
    suction[i] = l.CL_vortex * std::sin(20.0 * kPi / 180.0) / std::cos(a);
    kj[i] = l.CT_potential;
    std::printf("%d x %d: C_T suction %.6f, Kutta-Joukowski chordwise force %.6f\n", n, n, suction[i], kj[i]);
  }
  const double bound = 1.25 * (std::fabs(suction[1] - suction[0]) + std::fabs(kj[1] - kj[0]));
  EXPECT_LE(std::fabs(suction[1] - kj[1]), bound)
      << "24 x 24: suction " << suction[1] << " vs chordwise force " << kj[1] << ", margin "
      << bound - std::fabs(suction[1] - kj[1]);
}

// N and T of every strip from one Kutta-Joukowski force per bound vortex,
// against an independent solver: horseshoes {TE left, left, right, TE right}
// with legs to infinity along +x (the flat wake in the chord plane, closed
// semi-infinitely), the symmetry plane and the ground as reflections. The
// two systems are the same vortex sheet split differently (the library's
// legs run through every downstream bound-vortex end and its wake through
// nodes): equal to round-off. 64 unknowns, condition number about 1e2 to
// 1e3: 1e-10 relative.
TEST(ReferenceConsistency, NormalAndChordwiseForceFromOneForcePerBoundVortex) {
  for (std::optional<double> h : {std::optional<double>{}, std::optional<double>{0.2}}) {
    Case c = flat_delta(8, 8, "uniform", "model = \"flat\"");
    c.model.flat_wake_along_freestream = false;  // legs along the chord, the emulation's +x
    OperatingPoint op;
    op.alpha_deg = 12.0;
    op.height_over_span = h;
    const PointSolution s = solve_point(c, op);
    const Lattice& lat = s.lattice;
    const double a = op.alpha_deg * kPi / 180.0;
    test::System sys;
    for (int i = 0; i < lat.nspan; ++i)
      for (int k = 0; k < lat.nchord; ++k) {
        const std::size_t q = lat.index(k, i), ii = static_cast<std::size_t>(i);
        test::Horseshoe hs;
        hs.p = {lat.te_left[ii], lat.left[q], lat.right[q], lat.te_right[ii]};
        hs.bound = 1;
        sys.shoes.push_back(hs);
        sys.control.push_back(lat.control[q]);
        sys.normal.push_back({0.0, 0.0, 1.0});
      }
    sys.planes.push_back({{0.0, 0.0, 0.0}, {0.0, 1.0, 0.0}});
    if (h) {
      // Body axes: the ground is inclined at alpha, h b below the root
      // trailing edge (x = 1) along its normal (-sin a, 0, cos a).
      const Vec3 nrm{-std::sin(a), 0.0, std::cos(a)};
      const double hb = *h * s.planform.span;
      sys.planes.push_back({Vec3{1.0, 0.0, 0.0} - hb * nrm, nrm});
    }
    const Vec3 vinf{std::cos(a), 0.0, std::sin(a)};
    const Eigen::VectorXd g = test::solve(sys, vinf);
    ASSERT_EQ(g.size(), s.gamma.size());
    // Circulation: the library solves (V + v).n = 0 with n = -z, the same.
    for (Eigen::Index q = 0; q < g.size(); ++q)
      ASSERT_TRUE(test::near_rel(s.gamma(q), g(q), 1e-10, 1e-13)) << "gamma " << q;
    std::vector<std::vector<std::pair<test::Horseshoe, double>>> sets;
    for (const test::Horseshoe& hs : sys.shoes) sets.push_back(test::with_images(hs, sys.planes));
    for (int i = 0; i < lat.nspan; ++i) {
      double n_strip = 0.0, t_strip = 0.0;
      for (int k = 0; k < lat.nchord; ++k) {
        const std::size_t q = lat.index(k, i);
        const test::Horseshoe& hs = sys.shoes[q];
        const Vec3 l = hs.p[2] - hs.p[1];
        Vec3 v = vinf;
        for (std::size_t cc = 0; cc < sys.shoes.size(); ++cc)
          v += g(static_cast<Eigen::Index>(cc)) * test::imaged_velocity(sets[cc], 0.5 * (hs.p[1] + hs.p[2]),
                                                                        kInfluenceCutoffs);
        const Vec3 f = g(static_cast<Eigen::Index>(q)) * cross(v, l);
        n_strip += f.z / l.y;
        t_strip += -f.x / l.y;
      }
      const StripLoad& st = s.loads.strips[static_cast<std::size_t>(i)];
      const std::string where = std::string(h ? "h/b 0.2" : "free air") + ", strip " + std::to_string(i);
      EXPECT_TRUE(test::near_rel(st.normal_force, n_strip, 1e-10, 1e-13)) << where << " N";
      EXPECT_TRUE(test::near_rel(st.thrust, t_strip, 1e-10, 1e-13)) << where << " T";
    }
  }
}

// Thin-aerofoil closed form: the suction depends on A0 alone, and a
// trailing-edge flap of deflection d hinged at x_h changes A0 by
// d (1 - theta_h / pi) (cos theta_h = 1 - 2 x_h / c), so a flapped section
// at its ideal angle alpha_0 = -d (1 - theta_h / pi) has no leading-edge
// singularity, whatever load the flap carries. High-aspect-ratio
// rectangle (A = 20, full-span flap at 0.75 c, d = 6 deg: alpha_0 = -2 deg):
// the mid-span strip's singularity C(alpha) (linear in alpha) must vanish at
// alpha* = alpha_0 + alpha_i, alpha_i >= 0 the induced angle there, which
// lifting-line theory bounds by CL / (pi A e) with e >= 2/3 for a
// rectangle: 0 <= alpha* - alpha_0 <= 1.5 CL / (pi A). The whole-chordwise-
// force suction of Q6's earlier reference counts the flap's pressure drag
// and is printed for comparison (it does not vanish there).
TEST(ReferenceConsistency, FlapAtItsIdealAngleHasNoLeadingEdgeSuction) {
  const double d = 6.0, xh = 0.75;
  const double th = std::acos(1.0 - 2.0 * xh);
  const double alpha0_deg = -d * (1.0 - th / kPi);
  auto case_at = [&](bool singularity) {
    Case c = io::parse_case(
        "[planform]\nshape = \"trapezoid\"\nspan = 20.0\nroot_chord = 1.0\ntip_chord = 1.0\n"
        "[lattice]\nchordwise = 20\nspanwise = 24\nspacing = \"uniform\"\n[wake]\nmodel = \"flat\"\n"
        "[[flaps]]\nedge = \"trailing\"\nhinge = [[0.75, 0.0], [0.75, 10.0]]\ndeflection_deg = 6.0\n"
        "[flight]\nalpha_deg = [-2.0]\n");
    c.model.suction_from_leading_edge_singularity = singularity;
    return c;
  };
  const Case c = case_at(true);
  std::vector<double> alphas{alpha0_deg - 1.0, alpha0_deg, alpha0_deg + 1.0}, C, CL;
  for (double a : alphas) {
    OperatingPoint op;
    op.alpha_deg = a;
    op.flap_deflections_deg = {d};
    const PointSolution s = solve_point(c, op);
    C.push_back(s.loads.strips.front().le_singularity);
    CL.push_back(s.loads.CL_potential);
  }
  // C(alpha) is nearly linear (the right-hand side is sin(alpha - slope)):
  // its root by the secant through the two points that bracket it.
  const double slope = (C[2] - C[0]) / (alphas[2] - alphas[0]);
  ASSERT_GT(slope, 0.0);
  const std::size_t lo = C[1] < 0.0 ? 1 : 0;
  ASSERT_TRUE(C[lo] <= 0.0 && C[lo + 1] >= 0.0) << "no sign change of C within alpha_0 -/+ 1 deg";
  const double alpha_star = alphas[lo] - C[lo] * (alphas[lo + 1] - alphas[lo]) / (C[lo + 1] - C[lo]);
  const double cl_star = CL[1] + (CL[2] - CL[0]) / (alphas[2] - alphas[0]) * (alpha_star - alphas[1]);
  const double bound_deg = 1.5 * cl_star / (kPi * 20.0) * 180.0 / kPi;
  OperatingPoint op;
  op.alpha_deg = alpha0_deg;
  op.flap_deflections_deg = {d};
  const Loads old = solve_point(case_at(false), op).loads;
  std::printf("ideal angle %.4f deg (thin aerofoil), C = 0 at %.4f deg; alpha* - alpha_0 = %.4f deg, bound %.4f deg; "
              "CL %.4f; at alpha_0 C %.3g (mid-span), CL_v with the whole-chordwise-force suction %.3g\n",
              alpha0_deg, alpha_star, alpha_star - alpha0_deg, bound_deg, cl_star, C[1], old.CL_vortex);
  EXPECT_GE(alpha_star - alpha0_deg, 0.0) << "the induced angle must raise the angle of zero suction";
  EXPECT_LE(alpha_star - alpha0_deg, bound_deg) << "zero suction at " << alpha_star << " deg, thin-aerofoil "
                                                << alpha0_deg << " deg + induced angle <= " << bound_deg << " deg";
}
