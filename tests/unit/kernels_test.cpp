// Biot-Savart kernel against closed forms.
#include "vlmfig/kernels.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "test_util.hpp"

using namespace vlmfig;
using vlmfig::test::near_rel;

namespace {
constexpr double kPi = std::numbers::pi;
// A +-1e6 segment at distance 0.5 differs from the infinite line by
// ~d^2/(2 L^2) ~ 1e-13 relative; 1e-10 leaves room for rounding of the
// (nearly cancelling) r0.r1/|r1| - r0.r2/|r2| terms at that length.
constexpr double kLongLineTol = 1e-10;
// Closed forms evaluated in double: a few ulps.
constexpr double kClosedFormTol = 1e-13;
}  // namespace

TEST(Kernels, LongSegmentMatchesInfiniteLine) {
  const double d = 0.5;
  const Segment s{{-1e6, 0, 0}, {1e6, 0, 0}};
  const Vec3 v = segment_velocity(s, {0.3, 0, d}, kInfluenceCutoffs);
  // Gamma/(2 pi d), direction dl x r = x x z = -y.
  EXPECT_TRUE(near_rel(v.y, -1.0 / (2 * kPi * d), kLongLineTol));
  EXPECT_NEAR(v.x, 0.0, 1e-15);  // exact symmetry; only rounding remains
  EXPECT_NEAR(v.z, 0.0, 1e-15);
}

TEST(Kernels, FiniteSegmentClosedForm) {
  // v = 1/(4 pi d) (cos th1 - cos th2) for a point abeam the midpoint:
  // = 1/(4 pi d) * 2 L / sqrt(L^2 + d^2).
  const double L = 0.7, d = 0.3;
  const Segment s{{0, -L, 0}, {0, L, 0}};
  const Vec3 v = segment_velocity(s, {d, 0, 0}, kInfluenceCutoffs);
  const double expected = 1.0 / (4 * kPi * d) * 2 * L / std::sqrt(L * L + d * d);
  // dl = +y, r = +x: y x x = -z.
  EXPECT_TRUE(near_rel(v.z, -expected, kClosedFormTol));
  EXPECT_NEAR(v.x, 0.0, 1e-16);
  EXPECT_NEAR(v.y, 0.0, 1e-16);
}

TEST(Kernels, SemiInfiniteIsHalfOfInfiniteAbeamItsStart) {
  const double d = 0.25;
  const Vec3 v = semi_infinite_velocity({0, 0, 0}, {1, 0, 0}, {0, 0, d}, kInfluenceCutoffs);
  EXPECT_TRUE(near_rel(std::fabs(v.y), 1.0 / (4 * kPi * d), kClosedFormTol));
  // Same direction as a long finite segment starting at the origin.
  const Vec3 w = segment_velocity({{0, 0, 0}, {1e6, 0, 0}}, {0, 0, d}, kInfluenceCutoffs);
  EXPECT_TRUE(near_rel(v.y, w.y, kLongLineTol));
}

TEST(Kernels, ReversedSegmentNegatesExactly) {
  const Segment s{{0.1, 0.2, -0.05}, {0.4, 0.35, 0.02}};
  const Segment r{s.b, s.a};
  const Vec3 p{0.7, -0.3, 0.11};
  const Vec3 v = segment_velocity(s, p, kWakeCutoffs), w = segment_velocity(r, p, kWakeCutoffs);
  // Bitwise antisymmetry of the listing's formula (see influence.cpp).
  EXPECT_EQ(v.x, -w.x);
  EXPECT_EQ(v.y, -w.y);
  EXPECT_EQ(v.z, -w.z);
}

TEST(Kernels, CutoffsGiveZeroNotNaN) {
  const Segment s{{0, 0, 0}, {1, 0, 0}};
  for (const Vec3 p : {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{0.5, 0, 0}, Vec3{2.0, 0, 0}}) {
    const Vec3 v = segment_velocity(s, p, kInfluenceCutoffs);
    EXPECT_EQ(v.x, 0.0);
    EXPECT_EQ(v.y, 0.0);
    EXPECT_EQ(v.z, 0.0);
  }
  // Listing thresholds are default-REAL literals.
  EXPECT_EQ(kInfluenceCutoffs.radius, static_cast<double>(1e-9f));
  EXPECT_EQ(kWakeCutoffs.radius, static_cast<double>(1e-7f));
  EXPECT_EQ(kWakeCutoffs.cross, static_cast<double>(1e-8f));
}

TEST(Kernels, PowHalfIsPowToTheBit) {
  // pow_half must return pow(x, 0.5) exactly (the legacy kernel's SMAG).
  // 10^7 arguments over the magnitudes the kernel sees (squared lengths
  // 1e-12 .. 1e4 root chords^2, log-uniform): about 8,000 of them have
  // pow(x, .5) != sqrt(x) (measured 1 in 1,225), so a pow_half that
  // returned sqrt alone, or used too wide a window, fails here.
  std::uint64_t s = 88172645463325252ull;
  int mismatches = 0, pow_differs_from_sqrt = 0;
  volatile double half = 0.5;  // keep the compiler from turning pow(x, .5) into sqrt
  for (int i = 0; i < 10'000'000; ++i) {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    const double u = static_cast<double>(s >> 11) * 0x1.0p-53;
    const double x = std::pow(10.0, -12.0 + 16.0 * u);
    const double p = std::pow(x, half);
    if (pow_half(x) != p) ++mismatches;
    if (std::sqrt(x) != p) ++pow_differs_from_sqrt;
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_GT(pow_differs_from_sqrt, 1000);  // the test exercises the hard cases
  for (double x : {0.0, -0.0, -1.0, 1e-310, std::numeric_limits<double>::infinity(),
                   std::numeric_limits<double>::quiet_NaN(), 4.0, 2.0}) {
    const double p = std::pow(x, 0.5), q = pow_half(x);
    EXPECT_TRUE((std::isnan(p) && std::isnan(q)) || (p == q && std::signbit(p) == std::signbit(q))) << x;
  }
}
