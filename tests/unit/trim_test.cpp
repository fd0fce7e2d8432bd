// vlmfig::trim and `vlmfig trim`: the trimmed (alpha, delta) re-solved
// through analyze() and through `vlmfig run` give CL = target and CM = 0;
// refusals name their reason and exit with 2.
#include "vlmfig/trim.hpp"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <sys/wait.h>
#include <vector>

#include "test_util.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "../support/scratch.hpp"

namespace {

// 70 deg delta with the part-span trailing-edge elevon of
// examples/flap_derivatives.toml; moment reference at x = 0.62 c0 (ahead of
// the centroid 2/3 c0), flat wake.
std::string elevon_case(double moment_x, const std::string& wake = "flat", double alpha = 10.0,
                        double delta = 0.0, const std::string& height = "") {
  std::ostringstream s;
  s.precision(17);
  s << "title = \"trim test\"\n[planform]\nleading_edge_sweep_deg = 70.0\n[lattice]\nchordwise = 6\nspanwise = 6\n"
    << "[wake]\nmodel = \"" << wake << "\"\n[flight]\nalpha_deg = " << alpha << "\n"
    << (height.empty() ? "" : "height_over_span = " + height + "\n") << "[reference]\nmoment_x = " << moment_x
    << "\n[[flaps]]\nedge = \"trailing\"\nhinge = [[0.85, 0.05], [0.85, 0.28]]\ndeflection_deg = " << delta << "\n";
  return s.str();
}

struct CliRun {
  int status;
  std::string out;
};
CliRun run_cli(const std::string& args) {
  const std::string cmd = std::string(VLMFIG_CLI) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf{};
  while (p && fgets(buf.data(), buf.size(), p)) out += buf.data();
  const int st = p ? pclose(p) : -1;
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}
std::filesystem::path temp_file(const std::string& name, const std::string& text) {
  const auto p = vlmfig_test::process_scratch() / name;
  std::ofstream(p) << text;
  return p;
}

// The solver's own tolerance plus the re-solve: analyze() repeats the same
// arithmetic as the trim's last solve, so the residuals are those of the
// Newton stop test (1e-6) to rounding.
constexpr double kCLTol = 1e-6;
constexpr double kCMTol = 1e-6;

}  // namespace

TEST(Trim, ResolvedThroughAnalyzeGivesTargetAndZeroMoment) {
  const vlmfig::Case c = vlmfig::io::parse_case(elevon_case(0.62));
  vlmfig::TrimRequest req;
  req.target_CL = 0.5;
  req.heights = {0.2, 0.5, std::nullopt};
  const vlmfig::TrimResult r = vlmfig::trim(c, req);
  ASSERT_EQ(r.points.size(), 3u);
  for (const vlmfig::TrimPoint& p : r.points) {
    ASSERT_TRUE(p.converged);
    vlmfig::Case check = c;  // a plain analysis of the trimmed point
    check.flight.alpha_deg = {p.alpha_deg};
    check.flight.height_over_span.clear();
    if (p.height_over_span) check.flight.height_over_span = {*p.height_over_span};
    check.flaps[0].deflection_deg = {p.deflection_deg};
    const vlmfig::Result a = vlmfig::analyze(check);
    ASSERT_EQ(a.points.size(), 1u);
    EXPECT_LT(std::abs(a.points[0].loads.CL - 0.5), kCLTol);
    EXPECT_LT(std::abs(a.points[0].loads.CM), kCMTol);
    // Lift lost: the same alpha with the flap at 0, from analyze.
    check.flaps[0].deflection_deg = {0.0};
    const vlmfig::Result u = vlmfig::analyze(check);
    EXPECT_NEAR(p.lift_lost, u.points[0].loads.CL - 0.5, 1e-12);  // same solve, rounding only
    // A TE-down flap adds lift (dCL/ddelta > 0): the sign of the lift lost is
    // opposite to the sign of the deflection.
    EXPECT_LT(p.lift_lost * p.deflection_deg, 0.0);
    EXPECT_GT(p.alpha_deg, 0.0);
    EXPECT_LT(p.alpha_deg, 45.0);
    EXPECT_LE(p.iterations, 10);  // Newton from (10 deg, 0): a few iterations on a near-linear problem
  }
  // Ground effect raises the lift curve slope: less alpha is needed near the ground.
  EXPECT_LT(r.points[0].alpha_deg, r.points[1].alpha_deg);
  EXPECT_LT(r.points[1].alpha_deg, r.points[2].alpha_deg);
}

TEST(Trim, ReferencePointAheadOfCentroidNeedsTrailingEdgeUp) {
  // Moment reference well ahead of the lift centre: the wing pitches nose
  // down at delta = 0, so the TE elevon must go up (delta < 0) and costs lift.
  const vlmfig::Case c = vlmfig::io::parse_case(elevon_case(0.58));
  vlmfig::TrimRequest req;
  req.target_CL = 0.5;
  req.heights = {0.5};
  const vlmfig::TrimPoint p = vlmfig::trim(c, req).points.at(0);
  EXPECT_LT(p.deflection_deg, 0.0);
  EXPECT_GT(p.lift_lost, 0.0);
  EXPECT_LT(p.CM_untrimmed, 0.0);  // nose-down untrimmed, as argued above
}

TEST(Trim, RelaxedWakeConverges) {
  const vlmfig::Case c = vlmfig::io::parse_case(elevon_case(0.62, "relaxed"));
  vlmfig::TrimRequest req;
  req.target_CL = 0.5;
  req.heights = {0.2};
  const vlmfig::TrimPoint p = vlmfig::trim(c, req).points.at(0);
  ASSERT_TRUE(p.converged);
  vlmfig::Case check = c;
  check.flight.alpha_deg = {p.alpha_deg};
  check.flight.height_over_span = {0.2};
  check.flaps[0].deflection_deg = {p.deflection_deg};
  const vlmfig::Result a = vlmfig::analyze(check);
  EXPECT_LT(std::abs(a.points[0].loads.CL - 0.5), kCLTol);
  EXPECT_LT(std::abs(a.points[0].loads.CM), kCMTol);
}

TEST(Trim, RefusesBeyondTravelAndAlphaRange) {
  const vlmfig::Case c = vlmfig::io::parse_case(elevon_case(0.62));
  vlmfig::TrimRequest req;
  req.target_CL = 0.5;
  req.heights = {std::nullopt};
  req.max_deflection_deg = 2.0;  // free-air trim needs about +3.3 deg (first test's case)
  try {
    vlmfig::trim(c, req);
    ADD_FAILURE() << "no refusal";
  } catch (const vlmfig::TrimRefused& e) {
    EXPECT_NE(std::string(e.what()).find("beyond its travel of +-2 deg"), std::string::npos) << e.what();
  }
  req.max_deflection_deg = 60.0;
  req.target_CL = -0.3;  // a negative CL needs alpha < 0
  try {
    vlmfig::trim(c, req);
    ADD_FAILURE() << "no refusal";
  } catch (const vlmfig::TrimRefused& e) {
    EXPECT_NE(std::string(e.what()).find("outside (0, 45) deg"), std::string::npos) << e.what();
  }
}

TEST(Trim, RefusesWhenTheWingWouldTouchTheGround) {
  // Trailing edge swept 20 deg aft: the tip trailing edge is 0.13 c0 behind
  // the root trailing edge (where h is measured) and drops 0.13 sin(alpha);
  // at h/b = 0.05 (h = 0.036 c0) alpha above ~16 deg touches, and CL = 0.8
  // trimmed needs more.
  std::string text = elevon_case(0.62);
  text.replace(text.find("leading_edge_sweep_deg = 70.0"), 29,
               "leading_edge_sweep_deg = 70.0\ntrailing_edge_sweep_deg = 20.0");
  const vlmfig::Case c = vlmfig::io::parse_case(text);
  vlmfig::TrimRequest req;
  req.target_CL = 0.8;
  req.heights = {0.05};
  try {
    vlmfig::trim(c, req);
    ADD_FAILURE() << "no refusal";
  } catch (const vlmfig::TrimRefused& e) {
    EXPECT_NE(std::string(e.what()).find("touch the ground"), std::string::npos) << e.what();
  }
}

// (Issue 12) Trim.UnreachableTrimmedLiftIsANumericalFailureNotARefusal was
// removed: its example, the arrow wing at h/b 0.05 whose CM = 0 line stalled
// Newton short of the ground at CL 0.6, no longer exists with one force per
// bound vortex (the reference now trims CL 0.6 there and refuses 0.65-0.9
// because the wing would touch the ground first, which
// RefusesWhenTheWingWouldTouchTheGround covers). A new example of a Newton stall
// is left to the trim work.
TEST(Trim, SelectFlap) {
  vlmfig::Case c = vlmfig::io::parse_case(elevon_case(0.62));
  EXPECT_EQ(vlmfig::select_flap(c, ""), 0u);
  EXPECT_EQ(vlmfig::select_flap(c, "0"), 0u);
  EXPECT_EQ(vlmfig::select_flap(c, "trailing"), 0u);
  EXPECT_THROW(vlmfig::select_flap(c, "1"), vlmfig::InputError);
  EXPECT_THROW(vlmfig::select_flap(c, "leading"), vlmfig::InputError);
  EXPECT_THROW(vlmfig::select_flap(c, "elevon"), vlmfig::InputError);
  c.flaps.clear();
  EXPECT_THROW(vlmfig::select_flap(c, ""), vlmfig::InputError);
}

TEST(TrimCli, TrimmedPointReRunThroughVlmfigRun) {
  const auto case_file = temp_file("elevon.toml", elevon_case(0.62));
  const auto out = vlmfig_test::process_scratch() / "out.json";
  const auto svg = vlmfig_test::process_scratch() / "out.svg";
  const CliRun r = run_cli("trim " + case_file.string() + " --cl 0.5 --height-over-span 0.2 0.5 free --flap 0 -o " +
                           out.string() + " --svg " + svg.string());
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream f(out);
  const nlohmann::json j = nlohmann::json::parse(f);
  EXPECT_EQ(j.at("schema"), "vlmfig-trim/1");
  ASSERT_EQ(j.at("points").size(), 3u);
  EXPECT_TRUE(j["points"][2]["height_over_span"].is_null());
  for (const auto& p : j.at("points")) {
    EXPECT_TRUE(p.at("converged").get<bool>());
    const std::string h = p["height_over_span"].is_null() ? "" : std::to_string(p["height_over_span"].get<double>());
    // JSON numbers are written round-trip (17 digits), and so is the case file.
    const auto check = temp_file("check.toml", elevon_case(0.62, "flat", p["alpha_deg"].get<double>(),
                                                           p["deflection_deg"].get<double>(), h));
    const CliRun run = run_cli("run " + check.string() + " --format json --quiet");  // its 6 x 6 lattice warns (coarse)
    ASSERT_EQ(run.status, 0) << run.out;
    const nlohmann::json rj = nlohmann::json::parse(run.out);
    EXPECT_LT(std::abs(rj["points"][0]["CL"].get<double>() - 0.5), kCLTol);
    EXPECT_LT(std::abs(rj["points"][0]["CM"].get<double>()), kCMTol);
  }
  std::ifstream sv(svg);
  const std::string s((std::istreambuf_iterator<char>(sv)), std::istreambuf_iterator<char>());
  EXPECT_EQ(s.find("nan"), std::string::npos);
  // The plotted schedule is the JSON's: series "delta" holds the in-ground
  // deflections by height (0.2, 0.5), "delta_free_air" the free-air one.
  const auto data_y = [&s](const std::string& id) {
    const std::size_t g = s.find("<g id=\"series-trim-" + id + "\"");
    EXPECT_NE(g, std::string::npos) << id;
    const std::size_t b = s.find("data-y=\"", g) + 8;
    std::istringstream in(s.substr(b, s.find('"', b) - b));
    std::vector<double> v;
    for (double x; in >> x;) v.push_back(x);
    return v;
  };
  const std::vector<double> d = data_y("delta"), df = data_y("delta_free_air");
  ASSERT_EQ(d.size(), 2u);
  ASSERT_EQ(df.size(), 2u);
  // SVG data attributes carry 12 significant digits (plot/svg.hpp).
  EXPECT_NEAR(d[0], j["points"][0]["deflection_deg"].get<double>(), 1e-9);
  EXPECT_NEAR(d[1], j["points"][1]["deflection_deg"].get<double>(), 1e-9);
  EXPECT_NEAR(df[0], j["points"][2]["deflection_deg"].get<double>(), 1e-9);
}

TEST(TrimCli, RefusalExitsTwoWithReasonAndNoFile) {
  const auto case_file = temp_file("elevon2.toml", elevon_case(0.62));
  const auto out = vlmfig_test::process_scratch() / "refused.json";
  std::filesystem::remove(out);
  const CliRun r = run_cli("trim " + case_file.string() + " --cl 0.5 --max-deflection 2 -o " + out.string());
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("beyond its travel"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(out));
  const CliRun bad = run_cli("trim " + case_file.string() + " --cl 0.5 --height-over-span -1");
  EXPECT_EQ(bad.status, 2) << bad.out;
  EXPECT_NE(bad.out.find("--height-over-span -1: must be a number > 0"), std::string::npos) << bad.out;
  const CliRun flap = run_cli("trim " + case_file.string() + " --cl 0.5 --flap 3");
  EXPECT_EQ(flap.status, 2) << flap.out;
  EXPECT_NE(flap.out.find("--flap 3: index out of range"), std::string::npos) << flap.out;
}

namespace {
// Central difference of (CL, CM) from two independent analyses of the case
// at x - h and x + h (alpha, or the flap's deflection).
std::pair<double, double> independent_slope(vlmfig::Case c, const vlmfig::TrimPoint& p, bool alpha, double h) {
  c.flight.height_over_span.clear();
  if (p.height_over_span) c.flight.height_over_span = {*p.height_over_span};
  c.flight.alpha_deg = alpha ? std::vector<double>{p.alpha_deg - h, p.alpha_deg + h} : std::vector<double>{p.alpha_deg};
  c.flaps[0].deflection_deg =
      alpha ? std::vector<double>{p.deflection_deg} : std::vector<double>{p.deflection_deg - h, p.deflection_deg + h};
  const vlmfig::Result r = vlmfig::analyze(c);
  return {(r.points.at(1).loads.CL - r.points.at(0).loads.CL) / (2 * h),
          (r.points.at(1).loads.CM - r.points.at(0).loads.CM) / (2 * h)};
}
}  // namespace

TEST(TrimStability, DerivativesNeutralPointAndMarginAgreeWithIndependentRuns) {
  const vlmfig::Case c = vlmfig::io::parse_case(elevon_case(0.62));
  // A pointed delta's mean aerodynamic chord is 2/3 of the root chord
  // (Simpson's rule is exact for the quadratic c^2: round-off only).
  EXPECT_NEAR(vlmfig::mean_aerodynamic_chord(c), 2.0 / 3.0, 1e-12);
  vlmfig::TrimRequest req;
  req.target_CL = 0.5;
  req.heights = {0.3, std::nullopt};
  const vlmfig::TrimResult r = vlmfig::trim(c, req);
  for (const vlmfig::TrimPoint& p : r.points) {
    // The trim differences over +-0.5 deg, these over +-0.25 deg: they differ
    // by the truncation error f''' h^2 / 6 (vortex lift's curvature), under
    // 1e-3 relative on this wing; 2e-3 leaves a factor 2.
    const auto [cla, cma] = independent_slope(c, p, true, 0.25);
    EXPECT_NEAR(p.CL_alpha_per_deg, cla, 2e-3 * std::abs(cla));
    EXPECT_NEAR(p.CM_alpha_per_deg, cma, 2e-3 * std::abs(cma) + 1e-6);
    const auto [cld, cmd] = independent_slope(c, p, false, 0.25);
    EXPECT_NEAR(p.CL_delta_per_deg, cld, 2e-3 * std::abs(cld));
    EXPECT_NEAR(p.CM_delta_per_deg, cmd, 2e-3 * std::abs(cmd));
    EXPECT_FALSE(p.stability_one_sided);
    // Neutral point: the moment about it does not change with alpha (to the
    // same truncation error, times the lever of dCM/dCL ~ 0.05).
    vlmfig::Case about_np = c;
    about_np.reference.moment_x = p.neutral_point_x;
    const auto [cla2, cma2] = independent_slope(about_np, p, true, 0.25);
    EXPECT_LT(std::abs(cma2 / cla2), 2e-4) << "dCM/dalpha / dCL/dalpha about the neutral point";
    // Static margins: the same length on the two chords (root chord 1, MAC 2/3).
    EXPECT_NEAR(p.static_margin_root, p.neutral_point_x - 0.62, 1e-12);
    EXPECT_NEAR(p.static_margin_mac, p.static_margin_root * 1.5, 1e-12);
    // Reference chord = root chord: the margin is -CM_alpha / CN_alpha, and
    // dCM/dCL = CM_alpha / CL_alpha (one rounding each).
    EXPECT_NEAR(p.static_margin_root, -p.CM_alpha_per_deg / p.CN_alpha_per_deg, 1e-12);
    EXPECT_NEAR(p.dCM_dCL, p.CM_alpha_per_deg / p.CL_alpha_per_deg, 1e-12);
  }
  // All three output formats carry the stability numbers.
  EXPECT_NE(vlmfig::write_trim_json(r).find("\"static_margin_mac\""), std::string::npos);
  EXPECT_NE(vlmfig::write_trim_csv(r).find("neutral_point_x,static_margin_mac,static_margin_root_chord"), std::string::npos);
  EXPECT_NE(vlmfig::write_trim_table(r).find("SM_mac"), std::string::npos);
}
