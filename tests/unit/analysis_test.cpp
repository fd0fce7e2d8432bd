// End-to-end analysis: the Fortran port's numbers, limits, linearity,
// capabilities (cranks, notch, cosine spacing, LE/TE flaps, sweeps,
// derivatives).
#include "vlmfig/analysis.hpp"

#include <numbers>

#include "test_util.hpp"
#include "vlmfig/io/toml_reader.hpp"

using namespace vlmfig;
using vlmfig::test::near_rel;

namespace {
// The legacy variant must reproduce the Fortran port to 1e-9 relative
// (issue contract); observed agreement is ~1e-14.
constexpr double kPortTol = 1e-9;

// These tests describe the legacy variant (the 1990 program): the case
// default is the reference variant, so it is selected explicitly.
Case legacy_case(std::string toml) {
  const std::string tag = "[model]\n";
  const auto at = toml.find(tag);
  if (at == std::string::npos) return io::parse_case(toml + "\n[model]\nvariant = \"legacy\"\n");
  toml.insert(at + tag.size(), "variant = \"legacy\"\n");
  return io::parse_case(toml);
}
// 4 x 6 lattice with a leading- and a trailing-edge flap (NCHORD < 5: the
// FLAPTE quirk Q9 matters), used by two tests below.
constexpr const char* kLeTeFlapCase = R"(
[lattice]
chordwise = 4
spanwise = 6
[flight]
alpha_deg = 18.0
[[flaps]]
edge = "leading"
hinge = [[0.3, 0.0], [1.0, 0.30]]
deflection_deg = 10.0
[[flaps]]
edge = "trailing"
hinge = [[0.85, 0.05], [0.85, 0.25]]
deflection_deg = -5.0
)";

Case listed() { return io::read_case_file(VLMFIG_EXAMPLES_DIR "/listed_1990.toml"); }

struct Expected {
  double CL_potential, CL_vortex, CL, CM_potential, CM_vortex, CM, Kp, Kv;
};

void expect_port(const Loads& l, const Expected& e) {
  EXPECT_TRUE(near_rel(l.CL_potential, e.CL_potential, kPortTol));
  EXPECT_TRUE(near_rel(l.CL_vortex, e.CL_vortex, kPortTol));
  EXPECT_TRUE(near_rel(l.CL, e.CL, kPortTol));
  EXPECT_TRUE(near_rel(l.CM_potential, e.CM_potential, kPortTol));
  EXPECT_TRUE(near_rel(l.CM_vortex, e.CM_vortex, kPortTol));
  EXPECT_TRUE(near_rel(l.CM, e.CM, kPortTol));
  EXPECT_TRUE(near_rel(l.Kp, e.Kp, kPortTol));
  EXPECT_TRUE(near_rel(l.Kv, e.Kv, kPortTol));
}
}  // namespace

// Expected values: build/bin/vlmfig-legacy (legacy_fortran/TOO.FOR, namelist
// build, double inputs) run on the namelist that io::write_namelist writes
// for the same case (result.txt, 17 digits).
TEST(AnalysisLegacy, ListedCaseMatchesFortranPort) {
  const Case c = listed();
  const PointSolution s = solve_point(c, operating_points(c).at(0));
  expect_port(s.loads, {1.02258058499805893, 1.03588373539027323, 2.05846432038833216, -8.29297977415165755e-01,
                        -4.83245952534714807e-01, -1.31254392994988045, 3.01247823481981936, 6.85416021466395975});
  EXPECT_EQ(s.wake_record.iterations, 10);  // truncated at NCOUNT = 20
  EXPECT_FALSE(s.wake_record.converged);
  EXPECT_TRUE(near_rel(s.wake_record.residual_deg, 9.75453757176541103e+01, 1e-6));  // acos near pi/2: looser
}

TEST(AnalysisLegacy, FreeAirFlatMatchesFortranPort) {
  const Case c = legacy_case("[planform]\nleading_edge_sweep_deg = 65.0\n[flight]\nalpha_deg = 10.0\n"
                                "[wake]\nmodel = \"flat\"\n");
  const PointSolution s = solve_point(c, operating_points(c).at(0));
  expect_port(s.loads, {0.36173233929000481, 0.094352546188748998, 0.45608488547875381, -0.24045660428352028,
                        -0.046875116610577021, -0.28733172089409731, 2.147900647740518, 3.1773254798261186});
  EXPECT_EQ(s.wake_record.iterations, 1);
}

TEST(AnalysisLegacy, CrankedNotchedCroppedDihedralGroundMatchesFortranPort) {
  const Case c = legacy_case(R"(
[planform]
leading_edge_sweep_deg = [75.0, 60.0]
leading_edge_crank_y = [0.15]
trailing_edge_sweep_deg = [0.0, 20.0]
trailing_edge_crank_y = [0.2]
tip_chord = 0.1
dihedral_deg = 2.0
[lattice]
chordwise = 6
spanwise = 5
[flight]
alpha_deg = 15.0
height_over_span = 0.3
[reference]
moment_x = 0.5
chord = 0.7
)");
  const PointSolution s = solve_point(c, operating_points(c).at(0));
  expect_port(s.loads, {0.096779774887139958, -0.081374164002708818, 0.01540561088443114, 0.070961146375619316,
                        0.24357823198611039, 0.31453937836172974, 0.4007751827444237, -1.2576225056463792});
}

TEST(AnalysisLegacy, LeadingAndTrailingEdgeFlapsMatchFortranPort) {
  const Case c = legacy_case(kLeTeFlapCase);
  const PointSolution s = solve_point(c, operating_points(c).at(0));
  expect_port(s.loads, {0.42280847202445926, 0.24666568081908416, 0.66947415284354339, -0.29171269396244043,
                        -0.12291801500439065, -0.41463070896683107, 1.5126855758552145, 2.7160494678408051});
}

TEST(AnalysisLegacy, NotchedTrailingEdgeConvergedWakeMatchesFortranPort) {
  const Case c = legacy_case(R"(
[planform]
leading_edge_sweep_deg = 60.0
trailing_edge_sweep_deg = 15.0
[lattice]
chordwise = 5
spanwise = 5
[flight]
alpha_deg = 12.0
height_over_span = 0.5
)");
  const PointSolution s = solve_point(c, operating_points(c).at(0));
  expect_port(s.loads, {0.53536901103647783, 0.16704175659454687, 0.70241076763102472, -0.39459253919936471,
                        -0.091395132831616752, -0.48598767203098148, 2.6913211904211627, 3.9505979477214366});
  EXPECT_TRUE(s.wake_record.converged);
  EXPECT_EQ(s.wake_record.iterations, 6);
  EXPECT_LT(s.wake_record.residual_deg, 0.01);
}

TEST(Analysis, FlatFreeAirIsLinearInSinAlpha) {
  // Flat wake along x, no flaps: Gamma ~ sin(alpha), WI ~ sin(alpha), so Kp
  // and Kv do not depend on alpha (the suction analogy's premise).
  Case c = legacy_case("[wake]\nmodel = \"flat\"\n[flight]\nalpha_deg = [4.0, 27.0]\n");
  const Result r = analyze(c);
  ASSERT_EQ(r.points.size(), 2u);
  // Only rounding differs between the two solves.
  EXPECT_TRUE(near_rel(r.points[0].loads.Kp, r.points[1].loads.Kp, 1e-12));
  EXPECT_TRUE(near_rel(r.points[0].loads.Kv, r.points[1].loads.Kv, 1e-12));
}

TEST(Analysis, GroundEffectVanishesFarFromTheGround) {
  // Image influence decays like (b/h)^2..3: at h/b = 1e4 it is far below 1e-7.
  const Case free = legacy_case("[wake]\nmodel = \"flat\"\n[flight]\nalpha_deg = 12.0\n");
  const Case far = legacy_case("[wake]\nmodel = \"flat\"\n[flight]\nalpha_deg = 12.0\nheight_over_span = 1e4\n");
  const Loads a = solve_point(free, operating_points(free)[0]).loads;
  const Loads b = solve_point(far, operating_points(far)[0]).loads;
  EXPECT_TRUE(near_rel(b.CL, a.CL, 1e-7));
  EXPECT_TRUE(near_rel(b.CM, a.CM, 1e-7));
  // Close to the ground the lift is larger (ground effect), as Fig. 3 of the report.
  const Case near = legacy_case("[wake]\nmodel = \"flat\"\n[flight]\nalpha_deg = 12.0\nheight_over_span = 0.1\n");
  EXPECT_GT(solve_point(near, operating_points(near)[0]).loads.CL, a.CL);
}

TEST(Analysis, SymmetricLoadingWithMirroredHalfWing) {
  // Root strip circulation must exceed the tip strip's for a delta wing;
  // the left-half image makes the centreline sidewash vanish, so the
  // relaxed wake's root line stays at y = 0.
  const Case c = legacy_case("[flight]\nalpha_deg = 15.0\n");
  const PointSolution s = solve_point(c, operating_points(c)[0]);
  EXPECT_GT(s.loads.strips.front().circulation, s.loads.strips.back().circulation);
  for (const Vec3& n : s.wake.left[0].nodes) EXPECT_NEAR(n.y, 0.0, 1e-14);  // symmetry: exact up to rounding
}

TEST(Analysis, CosineSpacingAgreesWithUniformAtFineLattice) {
  // Both discretisations converge to the same potential lift; at 12 x 12
  // they agree to a few percent (5% bound).
  const Case u = legacy_case("[wake]\nmodel=\"flat\"\n[lattice]\nchordwise=12\nspanwise=12\n[flight]\nalpha_deg=10.0\n");
  Case k = u;
  k.lattice.spacing = Spacing::cosine;
  const double a = solve_point(u, operating_points(u)[0]).loads.CL_potential;
  const double b = solve_point(k, operating_points(k)[0]).loads.CL_potential;
  EXPECT_TRUE(near_rel(b, a, 0.05));
  EXPECT_NE(a, b);
}

TEST(Analysis, SweepsAndDerivatives) {
  Case c = io::read_case_file(VLMFIG_EXAMPLES_DIR "/flap_derivatives.toml");
  const Result r = analyze(c);
  ASSERT_EQ(r.points.size(), 3u);  // three deflections
  for (const PointResult& p : r.points) {
    ASSERT_TRUE(p.derivatives);
    ASSERT_EQ(p.derivatives->dCL_ddelta_per_deg.size(), 1u);
    EXPECT_GT(p.derivatives->dCL_ddelta_per_deg[0], 0.0);  // TE-down flap adds lift
    EXPECT_LT(p.derivatives->dCM_ddelta_per_deg[0], 0.0);  // ... and a nose-down moment
    EXPECT_GT(*p.derivatives->dCL_dalpha_per_deg, 0.0);
  }
  // The central difference about 5 deg is bracketed by the secants of the
  // 0/5/10 deg sweep points (CL(delta) is smooth and nearly linear; 10%).
  const double secant = (r.points[2].loads.CL - r.points[0].loads.CL) / 10.0;
  EXPECT_TRUE(near_rel(r.points[1].derivatives->dCL_ddelta_per_deg[0], secant, 0.1));
}

TEST(Analysis, AlphaDerivativeMatchesClosedFormOfConstantKpKv) {
  // Flat free air: CL = Kp sin a cos^2 a + Kv sin^2 a cos a with constant
  // Kp, Kv; d/da is analytic. Central difference with h = 0.5 deg has a
  // truncation error h^2/6 |f'''/f'| ~ 1.3e-5 * O(10): 5e-4 relative bound.
  Case c = legacy_case("[wake]\nmodel=\"flat\"\n[flight]\nalpha_deg=14.0\n[derivatives]\nalpha=true\n");
  const Result r = analyze(c);
  const PointResult& p = r.points.at(0);
  const double a = 14.0 * std::numbers::pi / 180.0, kp = p.loads.Kp, kv = p.loads.Kv;
  const double s = std::sin(a), co = std::cos(a);
  const double dcl = kp * (co * co * co - 2 * s * s * co) + kv * (2 * s * co * co - s * s * s);
  EXPECT_TRUE(near_rel(*p.derivatives->dCL_dalpha_per_deg, dcl * std::numbers::pi / 180.0, 5e-4));
}

TEST(Analysis, LeadingEdgeFlapDownReducesLiftAtFixedAlpha) {
  // LE-down deflection raises DZDX ahead of the hinge, lowering
  // sin(alpha - atan(DZDX)) on those control points.
  const char* base = "[wake]\nmodel=\"flat\"\n[flight]\nalpha_deg=15.0\n[[flaps]]\nedge=\"leading\"\n"
                     "hinge=[[0.3,0.0],[1.0,0.3]]\ndeflection_deg=[0.0, 10.0]\n";
  const Result r = analyze(legacy_case(base));
  ASSERT_EQ(r.points.size(), 2u);
  EXPECT_LT(r.points[1].loads.CL_potential, r.points[0].loads.CL_potential);
}

TEST(Analysis, InvalidOperatingPointIsAnError) {
  const Case c = listed();
  OperatingPoint op = operating_points(c)[0];
  op.flap_deflections_deg.clear();
  EXPECT_THROW(solve_point(c, op), AnalysisError);
}

TEST(Analysis, GeometrySummaryInCaseUnits) {
  Case c = legacy_case("[planform]\nroot_chord = 2.0\n");
  const GeometrySummary g = geometry_summary(c);
  const double t = std::tan(20.0 * std::numbers::pi / 180.0);
  EXPECT_TRUE(near_rel(g.span, 2 * 2 * t, 1e-13));
  EXPECT_TRUE(near_rel(g.area, 4 * t, 1e-13));
  EXPECT_TRUE(near_rel(g.mean_chord, 1.0, 1e-13));
}

TEST(Analysis, FactorisationReuseGivesTheSameAnswer) {
  // analyze() reuses one factorisation for a free-air flat-wake alpha sweep;
  // solving each point from scratch must give the same numbers (only the
  // order of identical floating-point operations differs: none).
  const Case c = legacy_case("[wake]\nmodel=\"flat\"\n[flight]\nalpha_deg=[6.0, 13.0, 21.0]\n");
  const Result r = analyze(c);
  const auto ops = operating_points(c);
  for (std::size_t i = 0; i < ops.size(); ++i) {
    const Loads l = solve_point(c, ops[i]).loads;
    EXPECT_EQ(r.points[i].loads.CL, l.CL);
    EXPECT_EQ(r.points[i].loads.CM, l.CM);
  }
}

TEST(Analysis, ConvergenceSwitchAllNodes) {
  // The strict criterion (all nodes of one pass) can only take as many or
  // more iterations than the listing's sticky flags, and reports a
  // residual below tolerance when it converges.
  Case c = legacy_case("[planform]\nleading_edge_sweep_deg = 60.0\ntrailing_edge_sweep_deg = 15.0\n"
                          "[flight]\nalpha_deg = 12.0\nheight_over_span = 0.5\n");
  const WakeConvergence a = solve_point(c, operating_points(c)[0]).wake_record;
  c.model.wake_convergence_all_nodes = true;
  const WakeConvergence b = solve_point(c, operating_points(c)[0]).wake_record;
  EXPECT_GE(b.iterations, a.iterations);
  if (b.converged) {
    EXPECT_LT(b.residual_deg, c.wake.tolerance_deg);
  }
}

// Expected values: the lead's one-quirk what-if builds of the Fortran port
// (build/bin/vlmfig-legacy-alt-whatif-<tag>, legacy_fortran/CMakeLists.txt)
// on the namelist of the same case. Each switch must reproduce its build.
struct SwitchCase {
  const char* name;
  bool Model::*member;
  double cl, cm;
};

// The switch's name, not the struct's raw bytes, in gtest's and ctest's test list.
void PrintTo(const SwitchCase& s, std::ostream* os) { *os << s.name; }

class SwitchMatchesWhatIfBuild : public ::testing::TestWithParam<SwitchCase> {};

TEST_P(SwitchMatchesWhatIfBuild, ListedCase) {
  Case c = listed();
  c.model.*(GetParam().member) = true;
  const Loads l = solve_point(c, operating_points(c).at(0)).loads;
  EXPECT_TRUE(near_rel(l.CL, GetParam().cl, kPortTol));
  EXPECT_TRUE(near_rel(l.CM, GetParam().cm, kPortTol));
}

INSTANTIATE_TEST_SUITE_P(
    Quirks, SwitchMatchesWhatIfBuild,
    ::testing::Values(
        SwitchCase{"exact_image", &Model::exact_ground_image, 1.96654601246222382, -1.26121756050825407},
        SwitchCase{"all_bound", &Model::wake_velocity_all_bound_vortices, 1.40428780046201895, -1.01389440411315723},
        SwitchCase{"arm_bound", &Model::moment_arm_at_bound_vortex, 2.05846432038833216, -1.24910835102354989},
        SwitchCase{"first_normals", &Model::first_pass_deflected_normals, 2.05794086284821232,
                   -1.31223365246377788}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(Analysis, TeNchordSwitchMatchesWhatIfBuild) {
  Case c = legacy_case(std::string(kLeTeFlapCase) + "[model]\nte_points_move_for_any_nchord = true\n");
  const Loads l = solve_point(c, operating_points(c).at(0)).loads;
  EXPECT_TRUE(near_rel(l.CL, 6.68373337012403201e-01, kPortTol));
  EXPECT_TRUE(near_rel(l.CM, -4.14059946699400161e-01, kPortTol));
}

TEST(Analysis, SemiInfiniteClosureIsTheLimitOfALongWake) {
  // Flat free-air wake: one node plus a semi-infinite leg along the free
  // stream vs a finite wake 2e3 root chords long. The far wake's influence
  // on the wing beyond ~2e3 c0 is O((b/L)^2) ~ 1e-7, but the closing leg
  // runs along the free stream, not x: that tilt changes the wing downwash
  // by O(alpha) (2e-4 relative at 8 deg, ~3e-5 at 1 deg), hence alpha = 1
  // deg and a 1e-4 bound.
  Case fin = legacy_case("[wake]\nmodel=\"flat\"\nnodes=1\nnode_spacing=1000.0\n[flight]\nalpha_deg=1.0\n");
  Case inf = legacy_case("[wake]\nmodel=\"flat\"\nnodes=1\nnode_spacing=0.2\n[flight]\nalpha_deg=1.0\n"
                            "[model]\nwake_semi_infinite=true\n");
  const double a = solve_point(fin, operating_points(fin)[0]).loads.CL_potential;
  const double b = solve_point(inf, operating_points(inf)[0]).loads.CL_potential;
  EXPECT_TRUE(near_rel(b, a, 1e-4));
  // ... while the 1990 finite wake of 0.4 c0 is clearly different.
  Case shortw = legacy_case("[wake]\nmodel=\"flat\"\nnodes=1\nnode_spacing=0.2\n[flight]\nalpha_deg=1.0\n");
  EXPECT_FALSE(near_rel(solve_point(shortw, operating_points(shortw)[0]).loads.CL_potential, a, 1e-3));
}

TEST(Analysis, TracedWakeFollowsTheDownwashedStream) {
  // Traced wake in free air: each step rises by WAKDEL * (sin a + w)/(cos a + u);
  // the wing's downwash (w < 0 behind it) keeps the slope below tan(alpha).
  Case c = legacy_case("[flight]\nalpha_deg=10.0\n[model]\nwake_traced_node_to_node=true\n");
  const PointSolution s = solve_point(c, operating_points(c)[0]);
  const WakeLine& root = s.wake.left[0];
  Vec3 prev = root.te;
  for (const Vec3& n : root.nodes) {
    const double slope = (n.z - prev.z) / (n.x - prev.x);
    EXPECT_GT(slope, 0.0);
    EXPECT_LT(slope, std::tan(10.0 * std::numbers::pi / 180.0));
    prev = n;
  }
}
