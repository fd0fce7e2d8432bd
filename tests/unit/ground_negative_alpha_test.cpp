// Negative alpha in ground effect (issue 29, item 9): the reference variant
// takes it while every point of the wing is above the ground; the refusal
// below that names the least h/b, which for a flat delta at alpha < 0 is the
// apex's: c0 sin|alpha| / b (case.cpp validate; the lattice's first points
// lie a quarter panel behind the apex, so the analysis's check of the
// lattice alone would let the apex below the ground).
#include <cmath>
#include <numbers>

#include "test_util.hpp"
#include "vlmfig/analysis.hpp"
#include "vlmfig/io/toml_reader.hpp"

using namespace vlmfig;

namespace {
std::string delta65(double alpha, double hb) {
  return "[planform]\nleading_edge_sweep_deg = 65.0\n[lattice]\nchordwise = 8\nspanwise = 6\n[wake]\nmodel = \"flat\"\n"
         "[flight]\nalpha_deg = " + std::to_string(alpha) + "\nheight_over_span = " + std::to_string(hb) + "\n";
}
const double kSpan = 2.0 / std::tan(65.0 * std::numbers::pi / 180.0);  // b of a unit-root-chord 65 deg delta
}  // namespace

TEST(GroundNegativeAlpha, ApexAboveTheGroundIsAnalysed) {
  // alpha -4 at h/b 0.1: the apex is h - c0 sin 4 deg = 0.0933 - 0.0698 =
  // 0.0235 root chords above the ground, so the point is computed.
  ASSERT_GT(0.1 * kSpan - std::sin(4.0 * std::numbers::pi / 180.0), 0.02);
  const Result r = analyze(io::parse_case(delta65(-4.0, 0.1)));
  ASSERT_EQ(r.points.size(), 1u);
  EXPECT_TRUE(std::isfinite(r.points[0].loads.CL));
  EXPECT_LT(r.points[0].loads.CL, 0.0);  // a flat wing at negative incidence lifts downwards
}

TEST(GroundNegativeAlpha, ApexBelowTheGroundIsRefusedWithTheApexHeight) {
  // alpha -8: the apex needs h >= c0 sin 8 deg, h/b >= 0.1392 / 0.9326 = 0.149.
  const double need = std::sin(8.0 * std::numbers::pi / 180.0) / kSpan;
  try {
    io::parse_case(delta65(-8.0, 0.1));
    FAIL() << "no refusal";
  } catch (const io::CaseError& e) {
    const std::string m = e.what();
    EXPECT_EQ(e.key(), "flight.height_over_span[0]");
    EXPECT_NE(m.find("at alpha = -8 deg the apex is c0 sin|alpha|"), std::string::npos) << m;
    const std::string least = "the least h/b at this alpha is ";
    const std::size_t at = m.find(least);
    ASSERT_NE(at, std::string::npos) << m;
    // The message prints 6 significant digits: 1e-5 relative.
    EXPECT_NEAR(std::stod(m.substr(at + least.size())), need, 1e-5 * need) << m;
  }
  // Above the apex height it is computed.
  EXPECT_NO_THROW(analyze(io::parse_case(delta65(-8.0, need * 1.3))));  // clearance 0.04 c0: resolved by 8 panels
}
