// Camber and twist of the mean surface (surface.hpp): closed forms of the
// shape functions, the TOML keys, and the effect on the solution.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "vlmfig/analysis.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/surface.hpp"

using vlmfig::SurfaceShape;
using vlmfig::surface_at;

namespace {
constexpr double kPi = std::numbers::pi;
// Closed forms evaluated with a handful of operations: a few ulps.
constexpr double kRoundOff = 1e-14;
}  // namespace

TEST(Surface, ParabolicCamberClosedForm) {
  SurfaceShape s;
  s.camber_ratio = 0.04;
  const double c = 0.8;
  for (double xi : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    const auto p = surface_at(s, xi, 0.3, c);
    EXPECT_NEAR(p.z, 4.0 * 0.04 * c * xi * (1.0 - xi), kRoundOff);
    EXPECT_NEAR(p.dzdx, 4.0 * 0.04 * (1.0 - 2.0 * xi), kRoundOff);
  }
  EXPECT_NEAR(surface_at(s, 0.5, 0.0, c).z, 0.04 * c, kRoundOff);  // maximum camber m c at mid-chord
}

TEST(Surface, LinearTwistIsARotationAboutTheLeadingEdge) {
  SurfaceShape s;
  s.twist_tip_deg = -3.0;  // washout
  const auto root = surface_at(s, 0.6, 0.0, 1.0);
  EXPECT_EQ(root.z, 0.0);
  EXPECT_EQ(root.dzdx, 0.0);
  const auto tip = surface_at(s, 0.6, 1.0, 0.5);
  const double t = std::tan(-3.0 * kPi / 180.0);
  EXPECT_NEAR(tip.z, -0.6 * 0.5 * t, kRoundOff);  // nose-down: the TE rises
  EXPECT_NEAR(tip.dzdx, -t, kRoundOff);
}

TEST(Surface, TableIsBilinearAndReproducesALinearSurfaceExactly) {
  // z = 0.02 + 0.05 xi - 0.01 eta is reproduced exactly by bilinear interpolation.
  SurfaceShape s;
  s.table_xi = {0.0, 0.4, 1.0};
  s.table_eta = {0.0, 1.0};
  for (double eta : s.table_eta) {
    std::vector<double> row;
    for (double xi : s.table_xi) row.push_back(0.02 + 0.05 * xi - 0.01 * eta);
    s.table_z.push_back(row);
  }
  const double c = 0.7;
  const auto p = surface_at(s, 0.55, 0.35, c);
  EXPECT_NEAR(p.z, 0.02 + 0.05 * 0.55 - 0.01 * 0.35, kRoundOff);
  EXPECT_NEAR(p.dzdx, 0.05 / c, kRoundOff);
  EXPECT_TRUE(vlmfig::surface_issues(s).empty());
  s.table_z.pop_back();
  ASSERT_FALSE(vlmfig::surface_issues(s).empty());
  EXPECT_EQ(vlmfig::surface_issues(s).front().first, "surface.table_z");
}

TEST(Surface, TomlKeysAndValidationNameTheKey) {
  const auto c = vlmfig::io::parse_case(
      "[surface]\ncamber_ratio = 0.03\ntwist_tip_deg = -2.0\n", "t");
  EXPECT_DOUBLE_EQ(c.surface.camber_ratio, 0.03);
  EXPECT_DOUBLE_EQ(c.surface.twist_tip_deg, -2.0);
  try {
    (void)vlmfig::io::parse_case("[surface]\ncamber_ratio = 0.5\n", "t");
    ADD_FAILURE() << "camber 0.5 accepted";
  } catch (const vlmfig::io::CaseError& e) {
    EXPECT_EQ(e.key(), "surface.camber_ratio") << e.what();
  }
}

TEST(Surface, PositiveCamberAddsLiftLinearlyBothVariants) {
  // Thin-surface theory: the lift due to camber is linear in the camber and
  // positive for positive camber; a flat-wake case isolates it.
  for (const char* variant : {"legacy", "reference"}) {
    auto cl = [&](double m) {
      const std::string toml = std::string("[surface]\ncamber_ratio = ") + std::to_string(m) +
                               "\n[wake]\nmodel = \"flat\"\n[flight]\nalpha_deg = 8.0\n[model]\nvariant = \"" +
                               variant + "\"\n";
      const auto c = vlmfig::io::parse_case(toml, "camber");
      return vlmfig::solve_point(c, vlmfig::operating_points(c)[0]).loads.CL_potential;
    };
    const double c0 = cl(0.0), c1 = cl(0.01), c2 = cl(0.02);
    EXPECT_GT(c1, c0) << variant;
    // The slope term is linear in m, the z shift of the points second order:
    // the increments' ratio is 2 to 1 % (measured 2.005 on the reference
    // variant, 5 x 4, alpha 8 deg: a 0.25 % second-order share).
    EXPECT_NEAR((c2 - c0) / (c1 - c0), 2.0, 0.02) << variant;
  }
}
