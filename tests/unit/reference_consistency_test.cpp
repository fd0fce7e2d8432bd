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
// two evaluations differ by discretisation error only: the singularity
// read from the first panel (size h = c/N) carries the loading's regular
// part at relative order sqrt(h), i.e. N^-1/2, the Kutta-Joukowski sum
// converges as 1/N. So the difference must fall with every doubling of the
// lattice, asymptotically by 2^-1/2 = 0.71; asserted: by at least 0.9 (a
// lattice still short of the asymptotic range is allowed some slack, a
// missing factor such as cos(Lambda) would leave a constant difference).
TEST(ReferenceConsistency, LeadingEdgeSuctionIsTheChordwiseForceOfAFlatPlate) {
  const double a = 10.0 * kPi / 180.0;
  double previous = 0.0;
  for (int n : {6, 12, 24}) {
    const Case c = flat_delta(n, n, "uniform", "model = \"flat\"");
    const Loads l = loads_at(c, 10.0);
    const double suction = l.CL_vortex * std::sin(20.0 * kPi / 180.0) / std::cos(a);
    const double diff = std::fabs(suction - l.CT_potential) / l.CT_potential;
    std::printf("%d x %d: C_T suction %.6f, Kutta-Joukowski %.6f, relative difference %.4f\n", n, n, suction,
                l.CT_potential, diff);
    if (previous > 0.0) EXPECT_LT(diff, 0.9 * previous) << n << " x " << n << ": the two do not converge together";
    previous = diff;
  }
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
