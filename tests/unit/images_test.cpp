// Symmetry and ground images.
#include "vlmfig/images.hpp"

#include <numbers>

#include "test_util.hpp"

using namespace vlmfig;
using vlmfig::test::near_rel;

namespace {
// Symmetry cancellations are exact up to rounding of O(1) velocities.
constexpr double kSymmetryAbs = 1e-14;
}

TEST(Images, LeftMirrorSwapsAndNegatesY) {
  const Segment s{{0.1, 0.2, 0.3}, {0.4, 0.5, 0.6}};
  const Segment m = mirror_left(s);
  EXPECT_EQ(m.a.x, 0.4);
  EXPECT_EQ(m.a.y, -0.5);
  EXPECT_EQ(m.b.y, -0.2);
  EXPECT_EQ(m.b.z, 0.3);
}

TEST(Images, SymmetricPairHasNoSidewashOnCentreline) {
  ImageSet img;  // real + left mirror
  const Segment s{{0.3, 0.1, 0.0}, {0.5, 0.25, -0.02}};
  for (double x : {0.0, 0.4, 1.3}) {
    const Vec3 v = imaged_segment_velocity(s, {x, 0.0, 0.05}, img, kInfluenceCutoffs);
    EXPECT_NEAR(v.y, 0.0, kSymmetryAbs);
  }
}

TEST(Images, ExactGroundImageIsAMirror) {
  const double a = 20.0 * std::numbers::pi / 180.0;
  const GroundPlane g = make_ground_plane(0.15, a, true);
  // Involution: mapping twice gives the point back.
  const Vec3 p{0.4, 0.2, -0.03};
  const Vec3 q = ground_map(ground_map(p, g), g);
  EXPECT_NEAR(q.x, p.x, 1e-14);
  EXPECT_NEAR(q.z, p.z, 1e-14);
  // The root TE (x = 1, z = 0) is at height h above the ground plane, so
  // its image is 2h below along the plane normal (-sin a, 0, cos a).
  const Vec3 te = ground_map({1.0, 0.0, 0.0}, g);
  EXPECT_TRUE(near_rel(te.x, 1.0 + 2 * 0.15 * std::sin(a), 1e-14));
  EXPECT_TRUE(near_rel(te.z, -2 * 0.15 * std::cos(a), 1e-14));
  // With both images the normal velocity vanishes on the ground plane.
  ImageSet img;
  img.ground = g;
  const Segment s{{0.3, 0.1, 0.0}, {0.5, 0.25, -0.02}};
  const Vec3 n{-std::sin(a), 0.0, std::cos(a)};
  for (double t : {-0.5, 0.0, 0.7}) {
    const Vec3 on_ground = Vec3{g.x_intersection, 0.3, 0.0} + t * Vec3{std::cos(a), 0.0, std::sin(a)};
    const Vec3 v = imaged_segment_velocity(s, on_ground, img, kInfluenceCutoffs);
    EXPECT_NEAR(dot(v, n), 0.0, kSymmetryAbs);
  }
}

TEST(Images, LegacyGroundMapIsTheListingFormula) {
  const double a = 24.0 * std::numbers::pi / 180.0;
  const GroundPlane g = make_ground_plane(0.0727940468532, a, false);
  const Vec3 p{0.6, 0.1, -0.02};
  const double r = (1.0 - p.x) + 0.0727940468532 / std::sin(a);
  const Vec3 q = ground_map(p, g);
  // BIGSUB: QX = XSEC - R cos 2a; QZ = -z - R sin 2a cos 2a.
  EXPECT_TRUE(near_rel(q.x, 1.0 + 0.0727940468532 / std::sin(a) - r * std::cos(2 * a), 1e-14));
  EXPECT_TRUE(near_rel(q.z, -p.z - r * std::sin(2 * a) * std::cos(2 * a), 1e-14));
  EXPECT_EQ(q.y, p.y);
}
