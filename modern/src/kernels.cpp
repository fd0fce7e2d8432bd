// kernels.cpp - see kernels.hpp for the formula and its source.
#include "vlmfig/kernels.hpp"

#include <cmath>
#include <numbers>

namespace vlmfig {

namespace {
// SMAG: (x**2 + y**2 + z**2)**.5 with a real exponent (gfortran calls pow).
double magnitude(Vec3 v) noexcept { return std::pow(v.x * v.x + v.y * v.y + v.z * v.z, 0.5); }
}  // namespace

Vec3 segment_velocity(const Segment& s, Vec3 p, KernelCutoffs cut) noexcept {
  const Vec3 r0 = s.b - s.a;
  const Vec3 r1 = p - s.a;
  const Vec3 r2 = p - s.b;
  const Vec3 rc = cross(r1, r2);
  const double r1mag = magnitude(r1);
  const double r2mag = magnitude(r2);
  const double rcmag = magnitude(rc);
  // FACTOR
  if (!(rcmag > cut.cross)) return {};
  const double rc2 = rcmag * rcmag;
  const Vec3 fac1{rc.x / rc2, rc.y / rc2, rc.z / rc2};
  double fac2 = 0.0;
  if (std::fabs(r1mag) > cut.radius) fac2 = dot(r0, r1) / r1mag;
  if (std::fabs(r2mag) > cut.radius) fac2 = fac2 - dot(r0, r2) / r2mag;
  const double pi = std::numbers::pi;
  return {0.25 * fac2 * fac1.x / pi, 0.25 * fac2 * fac1.y / pi, 0.25 * fac2 * fac1.z / pi};
}

Vec3 semi_infinite_velocity(Vec3 start, Vec3 dir, Vec3 p, KernelCutoffs cut) noexcept {
  // Limit of segment_velocity for B = start + L dir, L -> infinity:
  // r0/|r0| -> dir, r1 x r2 / L -> r1 x (-dir)... written directly:
  //   v = 1/(4 pi) * (dir x r1)/|dir x r1|^2 * (1 + dir.r1/|r1|)
  const Vec3 r1 = p - start;
  const Vec3 c = cross(dir, r1);
  const double cmag = magnitude(c);
  if (!(cmag > cut.cross)) return {};
  const double r1mag = magnitude(r1);
  double f = 1.0;
  if (r1mag > cut.radius) f += dot(dir, r1) / r1mag;
  const double k = 0.25 * f / (std::numbers::pi * cmag * cmag);
  return k * c;
}

}  // namespace vlmfig
