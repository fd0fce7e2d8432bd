// The edges of the validation rules: the last accepted and the first refused
// value of each geometric limit, with the limit derived independently (closed
// forms of the planform), so a rule that drifts is caught from both sides.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "vlmfig/case.hpp"
#include "vlmfig/io/namelist.hpp"
#include "vlmfig/io/toml_reader.hpp"

using vlmfig::Case;
using vlmfig::validate;

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

// First issue's key, or "" when the case is valid.
std::string first_key(const Case& c) {
  const auto v = validate(c);
  return v.empty() ? std::string() : v.front().key;
}

Case with_flap(double x1, double y1, double x2, double y2, double defl = 8.5) {
  Case c;
  vlmfig::Flap f;
  f.hinge = {{{x1, y1}, {x2, y2}}};
  f.deflection_deg = {defl};
  c.flaps.push_back(f);
  return c;
}
}  // namespace

TEST(ValidateLimits, HingeOnTheLeadingEdgeIsAcceptedJustAheadIsRefused) {
  // 70 deg delta: LE x = y tan 70; semi-span tan 20 (root chord 1).
  const double y = 0.3, x_le = y * std::tan(70.0 * kDeg);
  EXPECT_EQ(first_key(with_flap(0.88, 0.0, x_le, y)), "");
  // DATA.FOR's outboard end (.88, .3203) is 2e-5 ahead of the LE: accepted
  // (the tolerance is 1e-3 root chords).
  EXPECT_EQ(first_key(with_flap(0.88, 0.0, 0.88, 0.3203)), "");
  EXPECT_EQ(first_key(with_flap(0.88, 0.0, x_le - 2e-3, y)), "flaps[0].hinge[1]");
  const double semi = std::tan(20.0 * kDeg);
  EXPECT_EQ(first_key(with_flap(0.95, 0.0, 1.0, semi)), "");  // the tip itself
  EXPECT_EQ(first_key(with_flap(0.95, 0.0, 1.0, semi + 2e-3)), "flaps[0].hinge[1]");
  EXPECT_EQ(first_key(with_flap(1.0 + 2e-3, 0.0, 1.0, 0.1)), "flaps[0].hinge[0]");  // behind the TE
}

TEST(ValidateLimits, DeflectionLimitIsSixtyDegreesInclusive) {
  EXPECT_EQ(first_key(with_flap(0.88, 0.0, 0.88, 0.3203, 60.0)), "");
  EXPECT_EQ(first_key(with_flap(0.88, 0.0, 0.88, 0.3203, -60.0)), "");
  const auto v = validate(with_flap(0.88, 0.0, 0.88, 0.3203, 60.5));
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(vlmfig::describe(v.front()), "flaps[0].deflection_deg[0] = 60.5: must be within [-60, 60] degrees");
}

TEST(ValidateLimits, CrankJustInsideTheTipIsAcceptedJustOutsideRefused) {
  // Double delta 80/60, crank at c = 0.1: the LE reaches the root-TE line
  // x = 1 at y = c + (1 - c tan 80) / tan 60 (the tip of an untapered,
  // unnotched wing).
  Case c;
  c.planform.leading_edge_sweep_deg = {80.0, 60.0};
  c.planform.leading_edge_crank_y = {0.1};
  const double semi = 0.1 + (1.0 - 0.1 * std::tan(80.0 * kDeg)) / std::tan(60.0 * kDeg);
  ASSERT_EQ(first_key(c), "");
  Case te = c;  // a TE crank with zero TE sweep on both sides: the shape is unchanged
  te.planform.trailing_edge_sweep_deg = {0.0, 0.0};
  te.planform.trailing_edge_crank_y = {semi - 1e-3};
  EXPECT_EQ(first_key(te), "");
  te.planform.trailing_edge_crank_y = {semi + 1e-3};
  EXPECT_EQ(first_key(te), "planform.trailing_edge_crank_y[0]");
  c.planform.leading_edge_crank_y = {semi + 1e-3};
  EXPECT_EQ(first_key(c), "planform.leading_edge_crank_y[0]");
}

TEST(ValidateLimits, NotchMustBeLessSweptThanTheLeadingEdge) {
  Case c;
  c.planform.trailing_edge_sweep_deg = {65.0};
  EXPECT_EQ(first_key(c), "");
  c.planform.trailing_edge_sweep_deg = {70.0};  // parallel edges never meet
  EXPECT_EQ(first_key(c), "planform.trailing_edge_sweep_deg[0]");
}

TEST(ValidateLimits, FortranPortTakesTheLargest1990ArraysAndNoMore) {
  Case c;
  c.model = vlmfig::model_preset(vlmfig::Variant::legacy);
  c.lattice.chordwise = 10;
  c.lattice.spanwise = 9;
  c.wake.nodes = 19;
  EXPECT_TRUE(vlmfig::io::fortran_port_issues(c).empty());
  for (int which = 0; which < 3; ++which) {
    Case d = c;
    (which == 0 ? d.lattice.chordwise : which == 1 ? d.lattice.spanwise : d.wake.nodes) += 1;
    const auto v = vlmfig::io::fortran_port_issues(d);
    ASSERT_EQ(v.size(), 1u) << which;
    EXPECT_EQ(v.front().key, which == 0 ? "lattice.chordwise" : which == 1 ? "lattice.spanwise" : "wake.nodes");
  }
  // The C++ legacy variant has no arrays: the same sizes are valid there.
  Case big = c;
  big.lattice.chordwise = 20;
  EXPECT_EQ(first_key(big), "");
}

TEST(ValidateLimits, CheckCaseRevalidatesAfterAVariantChange) {
  Case c = vlmfig::io::parse_case("[flight]\nalpha_deg = 0.0\n");  // reference variant: alpha 0 is valid
  c.model = vlmfig::model_preset(vlmfig::Variant::legacy);
  try {
    vlmfig::io::check_case(c);
    ADD_FAILURE() << "alpha = 0 accepted in the legacy variant";
  } catch (const vlmfig::io::CaseError& e) {
    EXPECT_EQ(e.key(), "flight.alpha_deg[0]");
    EXPECT_EQ(std::string(e.what()).rfind("flight.alpha_deg[0] = 0: must be nonzero", 0), 0u) << e.what();
  }
}
