// Issue 28: the pitch-rate derivatives (pitch_rate.hpp) and the flight-path
// angle ([flight] flight_path_deg).
//
//  * Camber equivalence: a wing pitching at q about x_ref sees the onset
//    wash q (x - x_ref) at every point, the wash a steady wing of the
//    parabolic camber z = -(x - x_ref)^2 qhat / c_ref sees (slope -2 qhat
//    (x - x_ref) / c_ref = -q (x - x_ref)). The camber is built into the
//    normals of the same lattice (the linear thin-surface model: the matrix
//    of the mean surface, the cambered normal in the onset-flow term) and
//    solved with the library's assembly; the rotation run's circulation
//    must be the same, free air and ground effect.
//  * Slender-wing theory (literature README 3.4): a pointed delta's CL_qhat
//    = pi A (1 - h), Cm_qhat = -pi A (3/4 - 5h/3 + h^2) (c_ref = c0) is the
//    A -> 0 limit of the lattice.
//  * Signs as AVL (CLq > 0, Cmq < 0 with the reference ahead of the centre
//    of pressure); the mirror z -> -z maps (alpha, qhat) to (-alpha,
//    -qhat); the reference-point transfer CLq(x2) = CLq(x1) + 2 (x1 - x2) /
//    c_ref CL_alpha; four lattices converge.
//  * The flight path: the ground is inclined at alpha + gamma, the wake
//    leaves along the free stream (alpha), so a descending wing's flat wake
//    rises above the ground-parallel line through its trailing edge by
//    sin(-gamma) per unit length; free air does not see gamma.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "test_util.hpp"
#include "vlmfig/analysis.hpp"
#include "vlmfig/converge.hpp"
#include "vlmfig/images.hpp"
#include "vlmfig/influence.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/io/writers.hpp"
#include "vlmfig/pitch_rate.hpp"
#include "vlmfig/solver.hpp"

using namespace vlmfig;

namespace {
constexpr double kPi = std::numbers::pi;

// A pointed delta of leading-edge sweep `sweep` (from the y axis), a uniform
// nc x ns lattice (every lattice key given: no variant default applies),
// flat wake unless `wake` says otherwise, moment reference x_ref (root
// chords).
Case delta(double sweep, int nc, int ns, double x_ref, const std::string& wake = "flat") {
  Case c = io::parse_case("[planform]\nleading_edge_sweep_deg = " + std::to_string(sweep) +
                          "\n[lattice]\nchordwise = " + std::to_string(nc) + "\nspanwise = " + std::to_string(ns) +
                          "\nspacing = \"uniform\"\n[wake]\nmodel = \"" + wake + "\"\n[flight]\nalpha_deg = [0.0]\n[reference]\nmoment_x = " +
                          std::to_string(x_ref) + "\n");
  return c;
}

OperatingPoint at(double alpha_deg, double qhat, std::optional<double> h = std::nullopt) {
  OperatingPoint op;
  op.alpha_deg = alpha_deg;
  op.pitch_rate_qhat = qhat;
  op.height_over_span = h;
  return op;
}

Derivatives derivatives_of(Case c) {
  c.derivatives.pitch_rate = true;
  return *analyze(c).points.at(0).derivatives;
}
}  // namespace

// Both solves factor matrices of the same lattice, wake and images (the
// pipeline's and the test's assembly are the same code) and the right-hand
// sides agree to the last bit but for the order of two products, so the
// circulations agree to the LU's round-off, N eps cond: 1e-10 of the
// largest circulation leaves a condition number up to ~1e3 on this 64-panel
// lattice (the equilibrated matrix's is far below; measured: 0, the same
// bits, since both right-hand sides round alike). A wrong sign
// or factor of q (2 qhat / c_ref) or a rotation about the wrong point is an
// O(1) difference.
TEST(PitchRate, RotationEqualsTheEquivalentParabolicCamber) {
  constexpr double kRel = 1e-10;
  for (const std::optional<double> h : {std::optional<double>(), std::optional<double>(0.3)}) {
    Case c = delta(70.0, 8, 8, 0.4);
    c.reference.chord = 0.8;  // c_ref differs from the root chord: q = 2 qhat / c_ref
    const double qhat = 0.02;
    Wake solved;  // the wake the circulation was solved with (a flat run moves it after)
    const SolveObserver keep = [&](int, const Lattice&, const Wake& w, const Eigen::VectorXd&) { solved = w; };
    const PointSolution rot = solve_point(c, at(0.0, qhat, h), nullptr, &keep);
    // The steady cambered wing: slope dz/dx = -2 qhat (x - x_ref) / c_ref at
    // every control point, in the normals' onset-flow term.
    const Lattice& lat = rot.lattice;
    const double q = 2.0 * qhat / 0.8;
    Eigen::VectorXd b(static_cast<Eigen::Index>(lat.size()));
    for (std::size_t i = 0; i < lat.size(); ++i) {
      const double slope = -q * (lat.control[i].x - 0.4);
      // Listing normal (sin d, 0, -cos d) linearised: d = atan(slope) ~
      // slope; b = -V_inf . n at alpha 0, V_inf = (1, 0, 0).
      b(static_cast<Eigen::Index>(i)) = -slope;
    }
    ImageSet images;
    if (h) images.ground = make_ground_plane(*h * rot.planform.span, 0.0, true);
    const std::vector<double> flat(lat.size(), 0.0);
    FastInfluence assembly(lat, images, flat, 0.0, kRelativeCutoffs);
    Eigen::MatrixXd a;
    assembly.matrix(solved, WakeClosure{true, Vec3{1.0, 0.0, 0.0}}, a);
    DenseSolver solver;
    ASSERT_TRUE(solver.factorize(a, true, reference_lu_backend()).ok);
    Eigen::VectorXd gamma;
    ASSERT_TRUE(solver.solve(b, gamma).ok);
    const double scale = gamma.cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0.0);
    const double diff = (rot.gamma - gamma).cwiseAbs().maxCoeff();
    std::printf("camber equivalence, %s: max |Gamma_rotation - Gamma_camber| = %.3g of max |Gamma|\n",
                h ? "h/b 0.3" : "free air", diff / scale);
    EXPECT_LT(diff, kRel * scale) << (h ? "ground effect" : "free air");
  }
}

// Literature README 3.4 (derived there): slender-wing theory, the A -> 0
// limit, CL_qhat = pi A (1 - h), Cm_qhat = -pi A (3/4 - 5h/3 + h^2) (c_ref =
// c0, h = x_ref / c0), and the lattice / slender ratios of an independent
// uniform horseshoe lattice (40 x 40) at h = 0: 0.922 (CL_qhat), 0.897
// (Cm_qhat) at A = 0.25, 0.966, 0.955 at A = 0.1. Asserted: at h = 0 the
// ratios within 0.01 of the independent lattice's (its finer 40 x 40
// lattice against this 20 x 20: the derivatives move by < 0.5 % between
// them) and within 5 % of the theory at A = 0.1 (the O(A) error of slender
// theory, 3.3 and 4.5 % there); at both h the error falls from A = 0.25 to
// A = 0.1 (the limit is approached; at h = 0.5 Cm_qhat = -pi A / 6 is a
// difference of nearly equal terms, so its ratio is further from 1). A
// round leading edge: the potential derivatives the theory is of.
TEST(PitchRate, SlenderDeltaTendsToSlenderWingTheory) {
  constexpr double kIndependent = 0.01, kTheory = 0.05;
  struct Independent {
    double aspect, cl_ratio, cm_ratio;
  };
  const Independent table[] = {{0.25, 0.922, 0.897}, {0.1, 0.966, 0.955}};
  for (double x_ref : {0.0, 0.5}) {
    double err_cl[2], err_cm[2];
    for (int n = 0; n < 2; ++n) {
      const double aspect = table[n].aspect;
      const double sweep = std::atan(4.0 / aspect) * 180.0 / kPi;  // A = 4 s0 / c0, tan(sweep) = c0 / s0
      Case c = delta(sweep, 20, 20, x_ref);
      c.model.leading_edge = LeadingEdge::round;
      const Derivatives d = derivatives_of(c);
      const double cl = kPi * aspect * (1.0 - x_ref);
      const double cm = -kPi * aspect * (0.75 - 5.0 * x_ref / 3.0 + x_ref * x_ref);
      const double rcl = *d.dCL_dqhat / cl, rcm = *d.dCM_dqhat / cm;
      std::printf("slender delta A %g, h %g: CL_qhat %.5f (theory %.5f, ratio %.4f), Cm_qhat %.5f (theory %.5f, "
                  "ratio %.4f)\n",
                  aspect, x_ref, *d.dCL_dqhat, cl, rcl, *d.dCM_dqhat, cm, rcm);
      err_cl[n] = std::fabs(rcl - 1.0);
      err_cm[n] = std::fabs(rcm - 1.0);
      if (x_ref == 0.0) {
        EXPECT_NEAR(rcl, table[n].cl_ratio, kIndependent) << "A " << aspect << " CL_qhat";
        EXPECT_NEAR(rcm, table[n].cm_ratio, kIndependent) << "A " << aspect << " Cm_qhat";
        if (n == 1) {
          EXPECT_LT(err_cl[n], kTheory);
          EXPECT_LT(err_cm[n], kTheory);
        }
      }
    }
    EXPECT_LT(err_cl[1], err_cl[0]) << "h " << x_ref;
    EXPECT_LT(err_cm[1], err_cm[0]) << "h " << x_ref;
  }
}

// AVL's signs: a nose-up rate lifts (the aft wing moves down into the air)
// and, about a point ahead of the pitch-rate load centre, pitches nose down
// (damping). Reference-point transfer: a rotation about x2 is the rotation
// about x1 plus the uniform wash q (x1 - x2), i.e. an alpha change of q
// (x1 - x2) rad, so CLq(x2) = CLq(x1) + (2 (x1 - x2) / c_ref) CL_alpha (per
// rad). Linear in potential flow (round edge, flat wake, free air, alpha
// 0); the alpha derivative's central difference (0.5 deg) has a relative
// error O(step^2) ~ 1e-5 on the wing's O(alpha^3) lift, and the sums round
// at 1e-13: 1e-4 of CLq.
TEST(PitchRate, SignsAsAvlAndTheReferencePointTransfer) {
  constexpr double kRel = 1e-4;
  Case c1 = delta(70.0, 10, 10, 0.25);
  c1.model.leading_edge = LeadingEdge::round;
  c1.derivatives.alpha = true;
  const Derivatives d1 = derivatives_of(c1);
  EXPECT_GT(*d1.dCL_dqhat, 0.0);
  EXPECT_LT(*d1.dCM_dqhat, 0.0);
  Case c2 = c1;
  c2.reference.moment_x = 0.6;
  const Derivatives d2 = derivatives_of(c2);
  const double cla_rad = *d1.dCL_dalpha_per_deg * 180.0 / kPi;
  EXPECT_TRUE(test::near_rel(*d2.dCL_dqhat, *d1.dCL_dqhat + 2.0 * (0.25 - 0.6) / 1.0 * cla_rad, kRel));
}

// The mirror z -> -z of a flat wing in free air maps (alpha, qhat) to
// (-alpha, -qhat) (the rotation's wash q (x - x_ref) is along z): every
// coefficient changes sign, with the vortex lift, flat and relaxed wake.
// Exact in IEEE arithmetic but for reordered sums: 1e-12 (floor 1e-14), as
// ReferenceConsistency's alpha antisymmetry. In ground effect the images
// break the mirror; the circulation, linear in the right-hand side, is
// still odd in qhat at alpha 0.
TEST(PitchRate, AntisymmetricInPitchRate) {
  constexpr double kRel = 1e-12, kAbs = 1e-14;
  for (const std::string wake : {"flat", "relaxed"}) {
    const Case c = delta(70.0, 6, 6, 0.5, wake);
    for (double a : {0.0, 8.0}) {
      const Loads p = solve_point(c, at(a, 0.03)).loads, n = solve_point(c, at(-a, -0.03)).loads;
      const std::string where = wake + ", alpha " + std::to_string(a);
      EXPECT_GT(std::fabs(p.CL), 1e-3) << where;
      EXPECT_TRUE(test::near_rel(n.CL, -p.CL, kRel, kAbs)) << where << " CL";
      EXPECT_TRUE(test::near_rel(n.CL_vortex, -p.CL_vortex, kRel, kAbs)) << where << " CL_v";
      EXPECT_TRUE(test::near_rel(n.CM, -p.CM, kRel, kAbs)) << where << " CM";
    }
  }
  const Case c = delta(70.0, 6, 6, 0.5);
  const PointSolution p = solve_point(c, at(0.0, 0.03, 0.2)), n = solve_point(c, at(0.0, -0.03, 0.2));
  const double scale = p.gamma.cwiseAbs().maxCoeff();
  EXPECT_LT((p.gamma + n.gamma).cwiseAbs().maxCoeff(), 1e-12 * scale) << "ground effect, circulation";
}

// In ground effect the pitch rate runs through the images (a nose-up rate
// adds lift near the ground too), relaxed wake included, and differs from
// free air: the derivative exists, is finite and positive.
TEST(PitchRate, GroundEffectAndRelaxedWake) {
  Case c = delta(70.0, 6, 6, 0.5, "relaxed");
  c.flight.alpha_deg = {12.0};
  const Derivatives free = derivatives_of(c);
  c.flight.height_over_span = {0.2};
  const Derivatives ground = derivatives_of(c);
  EXPECT_GT(*ground.dCL_dqhat, 0.0);
  EXPECT_LT(*ground.dCM_dqhat, 0.0);
  // The ground changes the derivative by more than the wake's convergence
  // noise (tolerance 0.01 deg: CL to ~1e-5).
  EXPECT_GT(std::fabs(*ground.dCL_dqhat - *free.dCL_dqhat), 1e-3);
}

// Four lattices (vlmfig converge): the study reports dCL_dqhat and
// dCM_dqhat with an observed order; the finest differences shrink.
TEST(PitchRate, ConvergesOnFourLattices) {
  Case c = delta(70.0, 4, 4, 0.5);
  c.derivatives.pitch_rate = true;
  const ConvergenceStudy st = converge(c, {{4, 4}, {6, 6}, {9, 9}, {13, 13}});
  bool seen = false;
  for (const QuantityConvergence& q : st.points.at(0).quantities) {
    if (q.name != "dCL_dqhat" && q.name != "dCM_dqhat") continue;
    seen = true;
    ASSERT_EQ(q.values.size(), 4u);
    const double d1 = std::fabs(*q.values[3] - *q.values[2]), d0 = std::fabs(*q.values[2] - *q.values[1]);
    EXPECT_LT(d1, d0) << q.name;
    ASSERT_TRUE(q.order.has_value()) << q.name;
    EXPECT_GT(*q.order, 0.0) << q.name;
  }
  EXPECT_TRUE(seen);
}

// The legacy variant (the 1990 program) has no pitch rate and no flight
// path: refused, naming the key; so are bad steps and angles.
TEST(PitchRate, RefusedWhereItDoesNotExist) {
  auto has = [](const Case& c, const std::string& key) {
    for (const ValidationIssue& i : validate(c))
      if (i.key == key) return true;
    return false;
  };
  Case c = delta(70.0, 4, 4, 0.5);
  c.flight.alpha_deg = {10.0};
  c.derivatives.pitch_rate = true;
  EXPECT_FALSE(has(c, "derivatives.pitch_rate"));
  Case legacy = c;
  legacy.model = model_preset(Variant::legacy);
  EXPECT_TRUE(has(legacy, "derivatives.pitch_rate"));
  legacy.derivatives.pitch_rate = false;
  legacy.flight.flight_path_deg = -3.0;
  EXPECT_TRUE(has(legacy, "flight.flight_path_deg"));
  Case bad = c;
  bad.derivatives.pitch_rate_step = 0.0;
  EXPECT_TRUE(has(bad, "derivatives.pitch_rate_step"));
  bad = c;
  bad.flight.flight_path_deg = std::nan("");
  EXPECT_TRUE(has(bad, "flight.flight_path_deg"));
  bad = c;
  // A negative pitch attitude alpha + gamma is taken while the wing stays
  // above the ground (the reference's exact image); -2 deg at h/b 0.03
  // puts the apex c0 sin 2 deg = 0.035 below the root TE, 0.022 above it.
  bad.flight.height_over_span = {0.3};
  bad.flight.flight_path_deg = -12.0;
  EXPECT_FALSE(has(bad, "flight.alpha_deg[0]"));
  bad.flight.height_over_span = {0.03};
  EXPECT_TRUE(has(bad, "flight.height_over_span[0]"));
}

// JSON (and back), CSV and the table carry the two derivatives.
TEST(PitchRate, WritersCarryTheDerivatives) {
  Case c = delta(70.0, 4, 4, 0.5);
  c.flight.alpha_deg = {10.0};
  c.derivatives.pitch_rate = true;
  const Result r = analyze(c);
  const Derivatives& d = *r.points.at(0).derivatives;
  const nlohmann::json j = io::to_json(r);
  const auto& jd = j.at("points").at(0).at("derivatives");
  EXPECT_EQ(jd.at("dCL_dqhat").get<double>(), *d.dCL_dqhat);
  EXPECT_EQ(jd.at("dCM_dqhat").get<double>(), *d.dCM_dqhat);
  const Result back = io::result_from_json(j);
  EXPECT_EQ(*back.points.at(0).derivatives->dCL_dqhat, *d.dCL_dqhat);
  EXPECT_EQ(*back.points.at(0).derivatives->dCM_dqhat, *d.dCM_dqhat);
  const std::string csv = io::write_csv(r);
  EXPECT_NE(csv.find(",dCL_dqhat,dCM_dqhat"), std::string::npos);
  EXPECT_NE(io::write_table(r).find("CLq"), std::string::npos);
}

// The flight path: the ground at alpha + gamma, the flat wake along the
// free stream. Its last node's height above the ground exceeds the
// trailing edge's by L sin(-gamma) (L its distance from the trailing edge):
// a descending wing's wake lies above the ground-parallel line. Straight
// lines and one plane: 1e-12 root chords.
TEST(FlightPath, TheWakeLeavesAlongTheFlightPath) {
  constexpr double kAbs = 1e-12;
  Case c = delta(70.0, 6, 6, 0.5);
  c.flight.alpha_deg = {10.0};
  c.flight.flight_path_deg = -4.0;
  const OperatingPoint op = at(10.0, 0.0, 0.3);
  Wake solved;  // the wake the loads belong to (a flat run moves it after)
  const SolveObserver keep = [&](int, const Lattice&, const Wake& w, const Eigen::VectorXd&) { solved = w; };
  const PointSolution s = solve_point(c, op, nullptr, &keep);
  const GroundPlane g =
      make_ground_plane(0.3 * s.planform.span, ground_inclination_rad(c, 10.0 * kPi / 180.0), true);
  for (const WakeLine& line : solved.left) {
    const Vec3 last = line.nodes.back();
    const double dist = std::sqrt(dot(last - line.te, last - line.te));
    EXPECT_NEAR(height_above_ground(last, g) - height_above_ground(line.te, g), dist * std::sin(4.0 * kPi / 180.0),
                kAbs);
  }
  // Free air does not see the flight path (no ground to incline): exactly.
  Case air = c;
  air.flight.flight_path_deg = 0.0;
  EXPECT_EQ(solve_point(c, at(10.0, 0.0)).loads.CL, solve_point(air, at(10.0, 0.0)).loads.CL);
  // In ground effect it does.
  EXPECT_NE(s.loads.CL, solve_point(air, op).loads.CL);
}

// The force: F = Gamma (V_rel + v) x l at every bound vortex, V_rel the
// rotation's relative velocity included. On a cambered wing (bound vortices
// above the rotation axis z = 0) the rotation's -q z in x changes the
// normal force at first order. The bound vortices' normal force C_N is
// summed here by hand from the solve's circulation and the library's
// induced velocities (the same kernels, the same order of the sum as
// loads.cpp up to the strip weight's association): 1e-12 of C_N. Without
// the rotation's term in the force the sums differ by about q z Gamma /
// Gamma V ~ 1e-3 of C_N.
TEST(PitchRate, BoundVortexForceHasTheRelativeVelocity) {
  constexpr double kRel = 1e-12;
  Case c = delta(70.0, 6, 6, 0.5);
  c.surface.camber_ratio = 0.06;
  c.flight.alpha_deg = {10.0};
  const double alpha = 10.0 * kPi / 180.0;
  Wake solved;
  const SolveObserver keep = [&](int, const Lattice&, const Wake& w, const Eigen::VectorXd&) { solved = w; };
  const PointSolution s = solve_point(c, at(10.0, 0.05), nullptr, &keep);
  const Lattice& lat = s.lattice;
  std::vector<Vec3> mid;
  for (std::size_t q = 0; q < lat.size(); ++q) mid.push_back(0.5 * (lat.left[q] + lat.right[q]));
  const std::vector<int> none(mid.size(), -1);
  const WakeClosure closure{true, Vec3{std::cos(alpha), 0.0, std::sin(alpha)}};
  const std::vector<Vec3> v = induced_velocities_fast(lat, solved, ImageSet{}, s.gamma, closure, mid, none,
                                                      kRelativeCutoffs);
  const PitchRotation rot = pitch_rotation(c, 0.05);
  const Vec3 vinf{std::cos(alpha), 0.0, std::sin(alpha)};
  double cn = 0.0, cn_without = 0.0;
  for (int j = 0; j < lat.nspan; ++j) {
    const double weight = 4.0 * lat.strip_width[static_cast<std::size_t>(j)] / s.planform.area;
    double strip = 0.0, strip_without = 0.0;
    for (int k = 0; k < lat.nchord; ++k) {
      const std::size_t q = lat.index(k, j);
      const Vec3 seg = lat.right[q] - lat.left[q];
      const double g = s.gamma(static_cast<Eigen::Index>(q));
      strip += (g * cross(vinf + v[q] + rotation_velocity(rot, mid[q]), seg)).z / seg.y;
      strip_without += (g * cross(vinf + v[q], seg)).z / seg.y;
    }
    cn += strip * weight;
    cn_without += strip_without * weight;
  }
  EXPECT_TRUE(test::near_rel(s.loads.CN_potential, cn, kRel));
  EXPECT_GT(std::fabs(cn - cn_without), 1e3 * kRel * std::fabs(cn)) << "the rotation's force term is too small to test";
}

// The relaxed wake of a steady pull-up follows the relative velocity: in
// the body frame the air behind x_ref rises at q (x - x_ref), so the wake
// bends up against the non-rotating wing's by about q/2 [(x - x_ref)^2 -
// (x_te - x_ref)^2] at its end. The circulation grows with q too, and its
// added downwash lowers the wake, so the rise is less than that kinematic
// estimate (measured 0.70 of it here): asserted between half of it and all
// of it. A wake traced along the induced velocity alone moves by the
// circulation change only: down, the other sign.
TEST(PitchRate, RelaxedWakeFollowsTheRelativeVelocity) {
  const Case c = delta(70.0, 6, 6, 0.5, "relaxed");
  const double qhat = 0.02;
  const PointSolution p = solve_point(c, at(10.0, qhat)), z = solve_point(c, at(10.0, 0.0));
  const PitchRotation rot = pitch_rotation(c, qhat);
  const WakeLine& lp = p.wake.left.front();
  const WakeLine& lz = z.wake.left.front();
  const double x_end = lz.nodes.back().x, x_te = lz.te.x;
  const double expected = 0.5 * rot.q * ((x_end - rot.x0) * (x_end - rot.x0) - (x_te - rot.x0) * (x_te - rot.x0));
  const double rise = lp.nodes.back().z - lz.nodes.back().z;
  EXPECT_GT(rise, 0.5 * expected);
  EXPECT_LT(rise, expected);
}
