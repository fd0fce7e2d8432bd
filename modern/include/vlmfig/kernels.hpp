// kernels.hpp - Biot-Savart law for a straight vortex segment (pure, noexcept).
//
// Source: NASA CR-185572, Appendix B, subroutines BIGSUB, CROSS, SMAG, DOT,
// FACTOR. The segment runs from endpoint A (the listing's Q_X,Q_Y,Q_Z) to
// endpoint B (Q_U,Q_V,Q_W); circulation is positive along A -> B
// (right-hand rule). With r0 = B - A, r1 = P - A, r2 = P - B:
//
//   v = 1/(4 pi) * (r1 x r2) / |r1 x r2|^2 * ( r0.r1/|r1| - r0.r2/|r2| )
//
// Cut-offs exactly as in the listing: the r0.r1/|r1| (r0.r2/|r2|) term is
// dropped when |r1| (|r2|) <= radius_cutoff, and the whole velocity is zero
// when |r1 x r2| <= cross_cutoff. Magnitudes are computed as pow(x, 0.5)
// to mirror the Fortran x**.5.
#pragma once

#include "vlmfig/vec3.hpp"

namespace vlmfig {

struct Segment {
  Vec3 a;  // start (listing: QX, QY, QZ)
  Vec3 b;  // end   (listing: QU, QV, QW)
};

struct KernelCutoffs {
  double radius;  // |r1|, |r2| threshold
  double cross;   // |r1 x r2| threshold
};

// The listing's thresholds are default-REAL literals (.000000001 etc.), so
// their double values are those of the nearest float.
// Influence-coefficient phase of BIGSUB (NEVEN = 1).
inline constexpr KernelCutoffs kInfluenceCutoffs{static_cast<double>(1.0e-9f),
                                                 static_cast<double>(1.0e-8f)};
// Wake-velocity phase of BIGSUB (NEVEN = 2).
inline constexpr KernelCutoffs kWakeCutoffs{static_cast<double>(1.0e-7f),
                                            static_cast<double>(1.0e-8f)};

// Velocity induced at p by a unit-circulation segment.
Vec3 segment_velocity(const Segment& s, Vec3 p, KernelCutoffs cut) noexcept;

// Velocity induced at p by a unit-circulation semi-infinite straight vortex
// starting at `start` and running to infinity along unit vector `dir`
// (limit of segment_velocity as |B| -> infinity). Used only by the
// reference model's semi-infinite wake.
Vec3 semi_infinite_velocity(Vec3 start, Vec3 dir, Vec3 p, KernelCutoffs cut) noexcept;

}  // namespace vlmfig
