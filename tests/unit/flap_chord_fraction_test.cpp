// [[flaps]] chord_fraction (with span or span_fraction): the hinge placed at
// a fraction of the local chord, converted by the reader to the hinge points
// a user would compute by hand (issue 29, item 3).
#include <cmath>
#include <numbers>

#include "test_util.hpp"
#include "vlmfig/analysis.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/planform.hpp"

using namespace vlmfig;
using vlmfig::io::CaseError;
using vlmfig::io::parse_case;

namespace {

const double kCot65 = 1.0 / std::tan(65.0 * std::numbers::pi / 180.0);

std::string delta65(const std::string& flap, const std::string& edge = "trailing") {
  return "[planform]\nleading_edge_sweep_deg = 65.0\n[lattice]\nchordwise = 8\nspanwise = 6\n[wake]\nmodel = \"flat\"\n"
         "[flight]\nalpha_deg = [4.0, 8.0]\nheight_over_span = [0.2, \"free\"]\n[reference]\nmoment_x = 0.6\n"
         "[[flaps]]\nedge = \"" + edge + "\"\n" + flap + "deflection_deg = [-5.0, 10.0]\n";
}

std::string error_of(const std::string& toml) {
  try {
    parse_case(toml);
  } catch (const CaseError& e) {
    return e.what();
  }
  return "<no error>";
}

// Round-off of the planform's edges (a few ulps of x ~ 1, y ~ 0.5).
constexpr double kHingeTol = 1e-14;
// Results from hinges equal to round-off: the solve amplifies a 1e-16
// input change by the lattice's condition number (below 1e3 here), so 1e-12
// relative (absolute near zero) is round-off, not a modelling difference.
constexpr double kResultTol = 1e-12;

}  // namespace

TEST(FlapChordFraction, TrailingEdgeFlapOnThe65DegDeltaIsTheHandComputedHinge) {
  const Case byf = parse_case(delta65("chord_fraction = 0.8\n"));
  ASSERT_EQ(byf.flaps.size(), 1u);
  EXPECT_NEAR(byf.flaps[0].hinge[0][0], 0.8, kHingeTol);
  EXPECT_NEAR(byf.flaps[0].hinge[0][1], 0.0, kHingeTol);
  EXPECT_NEAR(byf.flaps[0].hinge[1][0], 1.0, kHingeTol);
  EXPECT_NEAR(byf.flaps[0].hinge[1][1], kCot65, kHingeTol);
  char hinge[160];
  std::snprintf(hinge, sizeof hinge, "hinge = [[0.8, 0.0], [1.0, %.17g]]\n", kCot65);
  const Case byh = parse_case(delta65(hinge));
  const Result a = analyze(byf), b = analyze(byh);
  ASSERT_EQ(a.points.size(), b.points.size());
  ASSERT_EQ(a.points.size(), 8u);
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    const Loads& la = a.points[i].loads;
    const Loads& lb = b.points[i].loads;
    for (auto [x, y] : {std::pair{la.CL, lb.CL}, {la.CM, lb.CM}, {la.CL_potential, lb.CL_potential}})
      EXPECT_NEAR(x, y, kResultTol * std::max(1.0, std::fabs(y))) << "point " << i;
  }
}

TEST(FlapChordFraction, SpanAndSpanFractionPlaceTheEnds) {
  // 0.25 and 0.75 of the semi-span, at 70 % of the local chord: the local
  // chord of a pointed delta is 1 - y / s, its leading edge at x = y / s.
  const Case c = parse_case(delta65("chord_fraction = 0.7\nspan_fraction = [0.25, 0.75]\n"));
  const double s = kCot65;
  for (int k = 0; k < 2; ++k) {
    const double eta = k == 0 ? 0.25 : 0.75;
    EXPECT_NEAR(c.flaps[0].hinge[k][1], eta * s, kHingeTol);
    EXPECT_NEAR(c.flaps[0].hinge[k][0], eta + 0.7 * (1.0 - eta), kHingeTol);
  }
  const Case d = parse_case(delta65("chord_fraction = 0.7\nspan = [0.1, 0.3]\n"));
  EXPECT_NEAR(d.flaps[0].hinge[0][1], 0.1, kHingeTol);
  EXPECT_NEAR(d.flaps[0].hinge[1][0], 0.3 / s + 0.7 * (1.0 - 0.3 / s), kHingeTol);
}

TEST(FlapChordFraction, LeadingEdgeFlapAndOtherPlanforms) {
  // Leading-edge flap at 15 % of the chord, root to tip.
  const Case le = parse_case(delta65("chord_fraction = 0.15\n", "leading"));
  EXPECT_NEAR(le.flaps[0].hinge[0][0], 0.15, kHingeTol);
  EXPECT_NEAR(le.flaps[0].hinge[1][0], 1.0, kHingeTol);  // the pointed tip
  // Trapezoid (span 4, root 1, tip 0.5, LE sweep 30 deg): x_LE = y tan 30, c = 1 - 0.5 y / 2.
  const std::string trap = "[planform]\nshape = \"trapezoid\"\nspan = 4.0\ntip_chord = 0.5\nleading_edge_sweep_deg = 30.0\n"
                           "[[flaps]]\nchord_fraction = 0.75\nspan = [0.5, 1.5]\ndeflection_deg = 5.0\n";
  const Case t = parse_case(trap);
  for (int k = 0; k < 2; ++k) {
    const double y = k == 0 ? 0.5 : 1.5;
    EXPECT_NEAR(t.flaps[0].hinge[k][0], y * std::tan(std::numbers::pi / 6) + 0.75 * (1.0 - 0.25 * y), kHingeTol);
  }
  // Elliptic (span 4, root 1): c = sqrt(1 - (y/2)^2), x_LE = (1 - c) / 4;
  // exact at the ends (y = 0 and y = 0.5 * 2 = 1).
  const Case e = parse_case("[planform]\nshape = \"elliptic\"\nspan = 4.0\n[[flaps]]\nchord_fraction = 0.8\n"
                            "span_fraction = [0.0, 0.5]\ndeflection_deg = 5.0\n");
  const double c1 = std::sqrt(1.0 - 0.5 * 0.5);
  EXPECT_NEAR(e.flaps[0].hinge[1][0], (1.0 - c1) / 4.0 + 0.8 * c1, kHingeTol);
  EXPECT_NEAR(e.flaps[0].hinge[0][0], 0.8, kHingeTol);
  // A root chord of 2 scales the hinge (case units).
  const Case r2 = parse_case("[planform]\nroot_chord = 2.0\nleading_edge_sweep_deg = 65.0\n[[flaps]]\nchord_fraction = 0.8\n");
  EXPECT_NEAR(r2.flaps[0].hinge[0][0], 1.6, 2 * kHingeTol);
  EXPECT_NEAR(r2.flaps[0].hinge[1][1], 2.0 * kCot65, 2 * kHingeTol);
}

TEST(FlapChordFraction, RefusedWithHingeOrOutOfRange) {
  const std::string both = error_of(delta65("chord_fraction = 0.8\nhinge = [[0.8, 0.0], [1.0, 0.46]]\n"));
  EXPECT_NE(both.find("flaps[0].chord_fraction = 0.8"), std::string::npos) << both;
  EXPECT_NE(both.find("together with flaps[0].hinge"), std::string::npos) << both;
  EXPECT_NE(error_of(delta65("chord_fraction = 1.0\n")).find("strictly between 0 and 1"), std::string::npos);
  EXPECT_NE(error_of(delta65("span = [0.0, 0.2]\nhinge = [[0.8, 0.0], [1.0, 0.46]]\n")).find("needs flaps[0].chord_fraction"),
            std::string::npos);
  const std::string wide = error_of(delta65("chord_fraction = 0.8\nspan = [0.0, 0.9]\n"));
  EXPECT_NE(wide.find("flaps[0].span = [0, 0.9]"), std::string::npos) << wide;
  EXPECT_NE(wide.find("b/2"), std::string::npos) << wide;
  EXPECT_NE(error_of(delta65("chord_fraction = 0.8\nspan_fraction = [0.5, 0.2]\n")).find("flaps[0].span_fraction"),
            std::string::npos);
  // Across a leading-edge crank the fraction cannot be one straight hinge.
  const std::string crank =
      error_of("[planform]\nleading_edge_sweep_deg = [75.0, 62.0]\nleading_edge_crank_y = [0.12]\n[[flaps]]\n"
               "chord_fraction = 0.8\n");
  EXPECT_NE(crank.find("crank at y = 0.12"), std::string::npos) << crank;
  // An invalid planform is named, not a flap.
  EXPECT_NE(error_of("[planform]\nleading_edge_sweep_deg = 95.0\n[[flaps]]\nchord_fraction = 0.8\n").find("planform.leading_edge_sweep_deg"),
            std::string::npos);
}
