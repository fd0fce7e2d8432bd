// images.cpp - see images.hpp.
#include "vlmfig/images.hpp"

#include <cmath>
#include <limits>

namespace vlmfig {

GroundPlane make_ground_plane(double height, double alpha_rad, bool exact) noexcept {
  GroundPlane g;
  g.alpha_rad = alpha_rad;
  g.height = height;
  g.normal = {-std::sin(alpha_rad), 0.0, std::cos(alpha_rad)};
  g.exact = exact;
  const double sa = std::sin(alpha_rad);
  if (!exact || sa != 0.0) {
    g.secdis = height / sa;             // GEOM: SECDIS = HOVB/DSIN(ALPHA)
    g.x_intersection = 1.0 + g.secdis;  // XSEC = 1.0 + SECDIS
  } else {
    // alpha = 0: the ground is parallel to the chord line, no intersection.
    g.secdis = std::numeric_limits<double>::infinity();
    g.x_intersection = std::numeric_limits<double>::infinity();
  }
  g.cos2a = std::cos(2.0 * alpha_rad);
  g.sin2a = std::sin(2.0 * alpha_rad);
  return g;
}

double height_above_ground(Vec3 p, const GroundPlane& g) noexcept {
  // n . (p - p0) with p0 = (1, 0, 0) - h n.
  return g.normal.x * (p.x - 1.0) + g.normal.y * p.y + g.normal.z * p.z + g.height;
}

Vec3 ground_map(Vec3 p, const GroundPlane& g) noexcept {
  if (g.exact) {
    const double d = height_above_ground(p, g);
    return p - (2.0 * d) * g.normal;
  }
  const double radius = (1.0 - p.x) + g.secdis;
  const double c2 = g.cos2a;
  const double s2 = g.sin2a;
  // BIGSUB: QX=XSEC-RADIUS*DCOS(2.*ALPHA); QZ=-PIGW-RADIUS*DSIN(2.*ALPHA)*DCOS(2.*ALPHA)
  return {g.x_intersection - radius * c2, p.y, -p.z - radius * s2 * c2};
}

Segment mirror_left(const Segment& s) noexcept {
  return {{s.b.x, -s.b.y, s.b.z}, {s.a.x, -s.a.y, s.a.z}};
}

Segment ground_image(const Segment& s, const GroundPlane& g) noexcept {
  return {ground_map(s.b, g), ground_map(s.a, g)};
}

std::array<Segment, 4> images_of(const Segment& s, const ImageSet& images) noexcept {
  std::array<Segment, 4> out{s, s, s, s};
  out[1] = mirror_left(s);
  if (images.ground) {
    out[2] = ground_image(s, *images.ground);
    out[3] = ground_image(out[1], *images.ground);
  }
  return out;
}

Vec3 imaged_segment_velocity(const Segment& s, Vec3 p, const ImageSet& images,
                             KernelCutoffs cut) noexcept {
  const auto segs = images_of(s, images);
  Vec3 v{};
  for (std::size_t i = 0; i < images.count(); ++i) v += segment_velocity(segs[i], p, cut);
  return v;
}

}  // namespace vlmfig
