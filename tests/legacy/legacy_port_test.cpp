// Tests of the faithful Fortran port (issue 2).
//
// These are NOT validation: the sanity cases check that the restored
// program runs clean under the checking build (-fcheck=all, signalling-NaN
// locals, traps on invalid/zero/overflow) and keeps the physical trends the
// report states.  Expected numbers come from closed forms (planform geometry)
// or from the listed build itself where the claim is "identical to the bit".
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "../support/legacy_runner.hpp"

using vlmfig_test::LegacyRun;
using vlmfig_test::run_legacy;
using vlmfig_test::slurp;

namespace {

constexpr double kPi = std::numbers::pi;
double deg(double d) { return d * kPi / 180.0; }

// Geometry identities are evaluated with a handful of operations in both the
// port and here: they agree to a few ulps; 1e-12 relative leaves room for that
// and nothing else.
constexpr double kGeometryRelTol = 1e-12;

// Print rounding of the OUT report's F9.4 fields: half a unit in the 4th decimal.
constexpr double kOutPrintTol = 0.5e-4 + 1e-12;

std::string case_file(const std::string& name) {
  return slurp(std::string(VLMFIG_LEGACY_CASES) + "/" + name);
}

// A namelist for the port, built from parts (PANEL.FOR and DATA.FOR names).
struct Nml {
  std::string panel = "NCHORD=5, NSPAN=4, NWAKE=10, WAKDEL=0.20";
  double alpha_deg = 10.0;
  int ige = 2;
  double hovb = 0.0;
  std::string planform =
      "LEEDS=1, SWEEP(1)=70.0, NTREDS=1, TWEEP(1)=0., SPOCK=.20, CT=0.0, CN=0.0,";
  std::string flaps = "NLEFL=0, NTEFL=0,";
  int ncmax = 19;

  std::string text() const {
    std::ostringstream s;
    s.precision(17);
    s << "&PANEL " << panel << " /\n&DATA ALPHA=" << alpha_deg << ", IGE=" << ige
      << ", HOVB=" << hovb << ", DI=0.0, CO(1)=1.0, CBAR=1.0, CMOM=0.0,\n " << planform
      << "\n " << flaps << "\n NCMAX=" << ncmax << " /\n";
    return s.str();
  }
};

std::string te_flap(double delta_deg) {
  std::ostringstream s;
  s << "NLEFL=0, NTEFL=1, ILINTI(1)=1, ILINTO(1)=5, TFANG(1)=0.0, TFLSWE(1)=0.0,"
       " TFINX(1)=1.0, TFINY(1)=0.0, TOUTX(1)=.88, TOUTY(1)=.3203, ITEFLEC(1)=1,"
       " DELTE(1)="
    << delta_deg << ",";
  return s.str();
}

// Full-span leading-edge flap of chordwise depth 0.15 on the 70 deg delta:
// hinge parallel to the leading edge through (0.15, 0), first flap inboard
// edge streamwise (ILIGN = 1), outboard end at the tip (1, tan 20 deg).
std::string le_flap(double delta_deg) {
  std::ostringstream s;
  s.precision(17);
  s << "NTEFL=0, NLEFL=1, ILIGN=1, FANG(1)=70.0, FLASWE(1)=20.0, FLINX(1)=0.15,"
       " FLINY(1)=0.0, FOUTX(1)=1.0, FOUTY(1)="
    << std::tan(deg(20.0)) << ", IDFLECT(1)=1, DELLE(1)=" << delta_deg << ", NUMEDGL=1,";
  return s.str();
}

void expect_clean(const LegacyRun& r) {
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
  EXPECT_EQ(r.stderr_text.find("Fortran runtime"), std::string::npos) << r.stderr_text;
  EXPECT_EQ(r.stderr_text.find("Floating point exception"), std::string::npos) << r.stderr_text;
  ASSERT_TRUE(r.has("CL")) << "no result file in " << r.dir;
  for (const char* key : {"CL_potential", "CL_vortex", "CL", "CM_potential", "CM_vortex", "CM",
                          "Kp", "Kv", "area", "span", "aspect_ratio", "residual_deg"}) {
    EXPECT_TRUE(std::isfinite(r.num(key))) << key << " = " << r.str(key);
  }
}

LegacyRun run_checked(const Nml& n, const std::string& tag) {
  return run_legacy(VLMFIG_LEGACY_CHECK, n.text(), tag);
}

}  // namespace

// ---------------------------------------------------------------- listed case

TEST(LegacyListedCase, RunsCleanUnderCheckingBuild) {
  const LegacyRun r = run_legacy(VLMFIG_LEGACY_LISTED_CHECK, "", "listed_check");
  expect_clean(r);
  // The listing's own iteration bookkeeping: phases are counted by NCOUNT, the
  // wake is moved in the even (phase-2) passes, and ZWAKEIN stops either on
  // convergence before NCOUNT reaches 19 or by truncation at NCOUNT = 20.
  const int ncount = static_cast<int>(r.num("ncount"));
  EXPECT_EQ(ncount % 2, 0);
  if (r.str("converged") == "no") {
    EXPECT_EQ(ncount, 20);
    EXPECT_NE(r.out_report.find("TRUNCATED AT NCOUNT="), std::string::npos);
  } else {
    EXPECT_LT(ncount, 19);
  }
}

TEST(LegacyListedCase, NamelistBuildEqualsListedBuildBitForBit) {
  const std::string nml = case_file("listed.nml");
  ASSERT_FALSE(nml.empty());
  for (const auto& [listed, namelist] :
       std::vector<std::pair<std::string, std::string>>{{VLMFIG_LEGACY_LISTED, VLMFIG_LEGACY},
                                                        {VLMFIG_LEGACY_LISTED_CHECK,
                                                         VLMFIG_LEGACY_CHECK}}) {
    const LegacyRun a = run_legacy(listed, "", "listed");
    const LegacyRun b = run_legacy(namelist, nml, "listed_nml");
    ASSERT_EQ(a.exit_code, 0) << a.stderr_text;
    ASSERT_EQ(b.exit_code, 0) << b.stderr_text;
    ASSERT_FALSE(a.result_bytes.empty());
    EXPECT_EQ(a.result_bytes, b.result_bytes) << listed << " vs " << namelist;
    EXPECT_EQ(a.out_report, b.out_report) << listed << " vs " << namelist;
  }
}

TEST(LegacyListedCase, OutReportCarriesTheResultFields) {
  const LegacyRun r = run_legacy(VLMFIG_LEGACY_LISTED, "", "listed_out");
  ASSERT_EQ(r.exit_code, 0);
  const std::vector<std::pair<std::string, std::string>> fields = {
      {"ANGLE OF ATTACK", "alpha_deg"},
      {"POTENTIAL LIFT COEFFICIENT", "CL_potential"}, {"VORTEX LIFT COEFFICIENT", "CL_vortex"},
      {"TOTAL LIFT COEFFICIENT", "CL"},         {"POTENTIAL PITCHING MOMENT", "CM_potential"},
      {"VORTEX PITCHING MOMENT", "CM_vortex"},  {"TOTAL PITCHING MOMENT", "CM"},
      {"POTENTIAL CONSTANT, KP", "Kp"},         {"VORTEX CONSTANT, KV", "Kv"}};
  for (const auto& [label, key] : fields) {
    const auto pos = r.out_report.find(label);
    ASSERT_NE(pos, std::string::npos) << label;
    const double printed = std::stod(r.out_report.substr(pos + label.size()));
    EXPECT_NEAR(printed, r.num(key), kOutPrintTol) << label;
  }
  // QUIRKS.md Q21: OUT prints its own, never assigned AR (GEOM's AR is a
  // local of GEOM), zero as in the 1990 static storage; the aspect ratio
  // itself is in the result file.
  const std::string label = "ASPECT RATIO";
  const auto pos = r.out_report.find(label);
  ASSERT_NE(pos, std::string::npos);
  EXPECT_EQ(std::stod(r.out_report.substr(pos + label.size())), 0.0);
  const double t = std::tan(deg(20.0));  // 70 deg delta: semispan = tan 20 deg, A = 4 tan 20 deg
  EXPECT_NEAR(r.num("aspect_ratio"), 4.0 * t, kGeometryRelTol * 4.0 * t);
}

// ------------------------------------------------- sanity (not validation!)

TEST(LegacySanity, FlatWakeTruncationStopsAfterFirstPass) {
  Nml n;
  n.ncmax = 2;  // the "forced to terminate after the flat wake" mode of Fig. 3.12
  const LegacyRun r = run_checked(n, "flat");
  expect_clean(r);
  EXPECT_EQ(r.num("ncount"), 2.0);
  EXPECT_EQ(r.str("converged"), "no");
  // Slender-wing theory bounds a finite-aspect-ratio Kp from above (pi A / 2
  // is exact only as A -> 0); a 5 x 4 lattice on A = 1.456 must lie below it
  // and well above half of it.
  const double slender = kPi * r.num("aspect_ratio") / 2.0;
  EXPECT_LT(r.num("Kp"), slender);
  EXPECT_GT(r.num("Kp"), 0.5 * slender);
}

TEST(LegacySanity, LiftGrowsWithAlphaOutOfGroundEffect) {
  double previous = 0.0;
  for (double a : {4.0, 8.0, 12.0, 16.0, 20.0, 24.0}) {
    Nml n;
    n.alpha_deg = a;
    const LegacyRun r = run_checked(n, "alpha");
    expect_clean(r);
    EXPECT_GT(r.num("CL"), previous) << "alpha " << a;
    EXPECT_GT(r.num("CL_vortex"), 0.0) << "alpha " << a;
    previous = r.num("CL");
  }
}

TEST(LegacySanity, GroundProximityRaisesLift) {
  Nml free_air;
  const LegacyRun oge = run_checked(free_air, "oge");
  expect_clean(oge);
  double previous = oge.num("CL_potential");
  for (double h : {1.0, 0.5, 0.3, 0.2}) {
    Nml n;
    n.ige = 4;
    n.hovb = h;
    const LegacyRun r = run_checked(n, "ge");
    expect_clean(r);
    EXPECT_GT(r.num("CL_potential"), previous) << "h/b " << h;
    EXPECT_GT(r.num("CL"), oge.num("CL")) << "h/b " << h;
    previous = r.num("CL_potential");
  }
}

TEST(LegacySanity, TrailingEdgeFlapDownRaisesLiftAndPitchesNoseDown) {
  for (int ige : {2, 4}) {
    Nml plain, flapped;
    plain.ige = flapped.ige = ige;
    plain.hovb = flapped.hovb = (ige == 4) ? 0.3 : 0.0;
    plain.flaps = te_flap(0.0);
    flapped.flaps = te_flap(8.5);
    const LegacyRun a = run_checked(plain, "te0");
    const LegacyRun b = run_checked(flapped, "te85");
    expect_clean(a);
    expect_clean(b);
    EXPECT_GT(b.num("CL"), a.num("CL")) << "IGE " << ige;
    EXPECT_LT(b.num("CM"), a.num("CM")) << "IGE " << ige;  // CM positive nose-up
  }
}

TEST(LegacySanity, LeadingEdgeFlapRunsCleanAndDroopLowersPotentialLift) {
  // Thin-aerofoil theory: a leading-edge flap deflected down at fixed alpha
  // lowers the lift (Delta Cl = -2 (theta_h - sin theta_h) delta).
  Nml plain, drooped;
  plain.flaps = le_flap(0.0);
  drooped.flaps = le_flap(10.0);
  const LegacyRun a = run_checked(plain, "le0");
  const LegacyRun b = run_checked(drooped, "le10");
  expect_clean(a);
  expect_clean(b);
  EXPECT_LT(b.num("CL_potential"), a.num("CL_potential"));
}

TEST(LegacySanity, NotchedArrowPlanformGeometryAndLift) {
  // Arrow wing: LE sweep 70 deg, notch CN = 0.2 (tips 0.2 behind the root TE),
  // straight swept TE from the root TE to the tip, so the tip chord is zero.
  const double cn = 0.2;
  const double semispan = (1.0 + cn) * std::tan(deg(20.0));
  const double te_sweep_deg = std::atan(cn / semispan) * 180.0 / kPi;
  std::ostringstream p;
  p.precision(17);
  p << "LEEDS=1, SWEEP(1)=70.0, NTREDS=1, TWEEP(1)=" << te_sweep_deg
    << ", SPOCK=.20, CT=0.0, CN=" << cn << ",";
  Nml n;
  n.planform = p.str();
  const LegacyRun r = run_checked(n, "arrow");
  expect_clean(r);
  // Closed form: two triangles (apex, root TE, tip): S = c0 * s, b = 2 s.
  EXPECT_NEAR(r.num("span"), 2.0 * semispan, kGeometryRelTol * 2.0 * semispan);
  EXPECT_NEAR(r.num("area"), semispan, kGeometryRelTol * semispan);
  EXPECT_NEAR(r.num("aspect_ratio"), 4.0 * semispan, kGeometryRelTol * 4.0 * semispan);
  EXPECT_GT(r.num("CL_potential"), 0.0);
  EXPECT_GT(r.num("CL_vortex"), 0.0);
}

TEST(LegacySanity, PointedDeltaGeometryMatchesClosedForm) {
  const LegacyRun r = run_checked(Nml{}, "delta");
  expect_clean(r);
  const double t = std::tan(deg(20.0));  // semispan of a unit-root-chord 70 deg delta
  EXPECT_NEAR(r.num("span"), 2.0 * t, kGeometryRelTol * 2.0 * t);
  EXPECT_NEAR(r.num("area"), t, kGeometryRelTol * t);
  EXPECT_NEAR(r.num("aspect_ratio"), 4.0 * t, kGeometryRelTol * 4.0 * t);
}

// ------------------------------------------------------------------- limits

namespace {
void expect_refused(const Nml& n, const std::string& name) {
  const LegacyRun r = run_legacy(VLMFIG_LEGACY, n.text(), "refuse");
  EXPECT_EQ(r.exit_code, 2) << name;
  EXPECT_NE(r.stderr_text.find(name), std::string::npos) << r.stderr_text;
  EXPECT_TRUE(r.result_bytes.empty()) << "a refused case must write no result";
  EXPECT_TRUE(r.out_report.empty()) << "a refused case must write no OUT report";
}
}  // namespace

TEST(LegacyLimits, CasesBeyondBlokArraysAreRefusedBeforeComputing) {
  Nml n;
  n.panel = "NCHORD=5, NSPAN=10, NWAKE=10, WAKDEL=0.20";  // COSUMX(20,10): NSPAN+1 <= 10
  expect_refused(n, "NSPAN");
  n.panel = "NCHORD=11, NSPAN=4, NWAKE=10, WAKDEL=0.20";  // XCP(10,10)
  expect_refused(n, "NCHORD");
  n.panel = "NCHORD=5, NSPAN=4, NWAKE=20, WAKDEL=0.20";  // XWVLLF(20,10): NWAKE+1 <= 20
  expect_refused(n, "NWAKE");
  n.panel = "NCHORD=5, NSPAN=4, NWAKE=10, WAKDEL=0.0";
  expect_refused(n, "WAKDEL");
}

TEST(LegacyLimits, LargestCaseWithinTheArraysRunsClean) {
  Nml n;
  n.panel = "NCHORD=10, NSPAN=9, NWAKE=19, WAKDEL=0.10";
  n.ncmax = 2;  // one flat-wake pass keeps the checking build quick
  expect_clean(run_checked(n, "largest"));
}

TEST(LegacyLimits, AlphaZeroIsRefusedBecauseTheListingDividesBySinAlpha) {
  Nml n;
  n.alpha_deg = 0.0;
  expect_refused(n, "ALPHA");
}

// ------------------------------------------------- alternative readings

TEST(LegacyAlternativeReadings, EachBuildsAndRunsCleanOnTheListedCase) {
  const std::string nml = case_file("listed.nml");
  const LegacyRun chosen = run_legacy(VLMFIG_LEGACY, nml, "alt_chosen");
  ASSERT_EQ(chosen.exit_code, 0);
  for (const char* exe : {VLMFIG_LEGACY_ALT_WI, VLMFIG_LEGACY_ALT_VEC2R, VLMFIG_LEGACY_ALT_FOUND,
                          VLMFIG_LEGACY_ALT_VPITCH}) {
    const LegacyRun alt = run_legacy(exe, nml, "alt");
    expect_clean(alt);
    // Reported, not asserted: the size of each alternative's effect is what
    // RESTORATION.md records.
    std::printf("%s: CL %.6f (chosen %.6f)  CM %.6f (%.6f)  Kv %.4f (%.4f)\n", exe,
                alt.num("CL"), chosen.num("CL"), alt.num("CM"), chosen.num("CM"),
                alt.num("Kv"), chosen.num("Kv"));
  }
}

// RESTORATION.md A-5: the scan's VPITCH reads YCP(I,J) with the COMMON I,
// which is NSPAN when ZWAKEIN calls VPITCH. Every control point of a strip has
// the strip's y, so for NSPAN <= NCHORD the row NSPAN is the same y as row 1
// and the two readings give the same bits; for NSPAN > NCHORD the row lies
// beyond the filled part of YCP (zero in blank COMMON), FOUND puts every
// strip's vortex force at the apex (ALOSS = 0), and with the moment reference
// at the apex (CMOM = 0) the vortex moment is exactly zero.
TEST(LegacyAlternativeReadings, VpitchPrintedReadingMattersOnlyWhenNspanExceedsNchord) {
  Nml n;  // 70 deg delta, 5 x 4, alpha 10 deg, free air, CMOM = 0
  const LegacyRun chosen54 = run_legacy(VLMFIG_LEGACY, n.text(), "a5_chosen_5x4");
  const LegacyRun printed54 = run_legacy(VLMFIG_LEGACY_ALT_VPITCH, n.text(), "a5_printed_5x4");
  ASSERT_EQ(chosen54.exit_code, 0) << chosen54.stderr_text;
  ASSERT_EQ(printed54.exit_code, 0) << printed54.stderr_text;
  EXPECT_EQ(chosen54.result_bytes, printed54.result_bytes);

  n.panel = "NCHORD=4, NSPAN=6, NWAKE=10, WAKDEL=0.20";
  const LegacyRun chosen = run_legacy(VLMFIG_LEGACY, n.text(), "a5_chosen_4x6");
  const LegacyRun printed = run_legacy(VLMFIG_LEGACY_ALT_VPITCH, n.text(), "a5_printed_4x6");
  expect_clean(chosen);
  expect_clean(printed);
  EXPECT_EQ(printed.num("CM_vortex"), 0.0);
  EXPECT_LT(chosen.num("CM_vortex"), 0.0);  // vortex lift aft of the apex: nose-down
  for (const char* key : {"CL_potential", "CL_vortex", "CM_potential", "Kp", "Kv"})
    EXPECT_EQ(chosen.str(key), printed.str(key)) << key << ": VPITCH changes only the vortex moment";
  std::printf("A-5 4 x 6, alpha 10, free air: CM %.6f (YCP(1,J)) vs %.6f (YCP(I,J))\n",
              chosen.num("CM"), printed.num("CM"));
}

// ------------------------------------------------------------ LEQT1F shim

TEST(LegacyLeqt1fShim, SolvesKnownSystemWithLeadingDimensionLargerThanOrder) {
  const LegacyRun r = run_legacy(VLMFIG_LEQT1F_CHECK, "", "leqt1f", "REGULAR");
  ASSERT_EQ(r.exit_code, 0) << r.stderr_text;
  const auto out = vlmfig_test::parse_key_values(slurp(r.dir / "stdout.txt"));
  EXPECT_EQ(out.at("ier"), "0");
  // Round-off of partial-pivot LU on a well-conditioned 3 x 3 (cond ~ 6) with
  // entries of order 1: a few ulps; 1e-14 absolute on solutions of order 1.
  EXPECT_LT(std::stod(out.at("max_error")), 1e-14);
}

TEST(LegacyLeqt1fShim, SingularMatrixStopsWithImslCode129) {
  const LegacyRun r = run_legacy(VLMFIG_LEQT1F_CHECK, "", "leqt1f_sing", "SINGULAR");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.stderr_text.find("IER= 129"), std::string::npos) << r.stderr_text;
  EXPECT_NE(r.stderr_text.find("singular"), std::string::npos) << r.stderr_text;
  EXPECT_EQ(slurp(r.dir / "stdout.txt").find("max_error"), std::string::npos)
      << "no solution may be printed after a singular factorisation";
}
