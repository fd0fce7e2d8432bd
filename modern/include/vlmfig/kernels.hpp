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

#include <cstddef>
#include <vector>

#include "vlmfig/vec3.hpp"

namespace vlmfig {

struct Segment {
  Vec3 a;  // start (listing: QX, QY, QZ)
  Vec3 b;  // end   (listing: QU, QV, QW)
};

struct KernelCutoffs {
  double radius;  // |r1|, |r2| threshold
  double cross;   // |r1 x r2| threshold
  // false: the listing's absolute thresholds (lengths in root chords).
  // true (Model::kernel_cutoffs_relative): scale-free thresholds, |r1| <=
  // radius |r0| and |r1 x r2| <= cross |r1| |r2| (the sine of the angle the
  // segment subtends; for a semi-infinite vortex |dir x r1| <= cross |r1|),
  // so that only points on the segment's line (to round-off) are cut off,
  // however small the panels.
  bool relative = false;
};

// The listing's thresholds are default-REAL literals (.000000001 etc.), so
// their double values are those of the nearest float.
// Influence-coefficient phase of BIGSUB (NEVEN = 1).
inline constexpr KernelCutoffs kInfluenceCutoffs{static_cast<double>(1.0e-9f),
                                                 static_cast<double>(1.0e-8f), false};
// Wake-velocity phase of BIGSUB (NEVEN = 2).
inline constexpr KernelCutoffs kWakeCutoffs{static_cast<double>(1.0e-7f),
                                            static_cast<double>(1.0e-8f), false};
// Model::kernel_cutoffs_relative: a point within 1e-10 of the segment's
// length (relative) of its line is on it. Round-off puts a point that is on
// the line about 1e-16 |p| / |r0| off it: 1e-10 covers panels down to 1e-6
// root chords, and a genuine neighbour (a control point half a panel from
// a vortex) subtends an angle of order 1.
inline constexpr KernelCutoffs kRelativeCutoffs{1.0e-10, 1.0e-10, true};

// pow(x, 0.5) to the bit, as the listing's x**.5 (gfortran calls pow),
// at a fraction of its cost. sqrt(x) is the correctly rounded root. glibc's
// pow (sysdeps/ieee754/dbl-64/e_pow.c) states its error as at most
// 0.509 ulp from its exp plus |y log x| * 1.3 * 2^-68 * 2^53 ulp from its
// log: for y = 0.5 and every normal x (|log x| <= 709) under 0.53 ulp. So
// where the exact root lies within kPowHalfWindow = 0.45 ulp of sqrt(x),
// pow cannot return a neighbour of sqrt(x) (0.55 ulp or more away) and
// returns sqrt(x) itself; the other ~10 % of arguments call pow (about 1 in
// 1,200 has pow and sqrt differ). tests/unit/kernels_test.cpp checks the
// equality on 10^7 arguments.
inline constexpr double kPowHalfWindow = 0.45;
double pow_half(double x) noexcept;

// Velocity induced at p by a unit-circulation segment.
Vec3 segment_velocity(const Segment& s, Vec3 p, KernelCutoffs cut) noexcept;

// Velocity induced at p by a unit-circulation semi-infinite straight vortex
// starting at `start` and running to infinity along unit vector `dir`
// (limit of segment_velocity as |B| -> infinity). Used only by the
// reference model's semi-infinite wake.
Vec3 semi_infinite_velocity(Vec3 start, Vec3 dir, Vec3 p, KernelCutoffs cut) noexcept;

// ---- Reference fast path (not used by the legacy variant) ----------------
//
// The same law evaluated over many segments at once, structure of arrays,
// magnitudes by std::sqrt (correctly rounded; pow(x, .5) may differ in the
// last bit, which the legacy variant must reproduce, so it keeps the scalar
// kernel above). The cut-offs are applied to squared magnitudes
// (|r1 x r2|^2 <= cross^2 etc.), the same test up to rounding.
//
// Optional vortex core (Model::wake_vortex_core): with d the distance of p
// from the segment's line, 1/d^2 is replaced by 1/(d^2 + delta^2), i.e.
// |r1 x r2|^2 by |r1 x r2|^2 + delta^2 |r0|^2 (the algebraic core of
// Scully / Vatistas n = 1: the swirl velocity grows linearly inside the
// core and is Gamma/(2 pi d) outside it).
// Core radius delta of Model::wake_vortex_core, root chords (0.14 of the
// 70 deg delta's semi-span, inside the 0.05..0.25 range of Krasny's
// vortex-sheet desingularisation, J. Fluid Mech. 167, 1986). Fixed in root
// chords, not tied to the lattice, so that the desingularised problem has a
// lattice-independent limit. 0.025 converged up to 20 x 20 but needed 40
// iterations at 40 x 40 (docs/performance.md).
inline constexpr double kWakeCoreRadius = 0.05;

struct SegmentBatch {
  std::vector<double> ax, ay, az, bx, by, bz, g;  // endpoints A, B; circulation
  void push(const Segment& s, double strength);
  void clear() noexcept;
  std::size_t size() const noexcept { return g.size(); }
};

// sum_j g_j v_j(p) over segments [begin, end) of the batch.
Vec3 batch_velocity(const SegmentBatch& b, std::size_t begin, std::size_t end, Vec3 p, KernelCutoffs cut,
                    double core2 = 0.0) noexcept;

// The component along n of the velocity of every segment [begin, end)
// separately (no core), g included: out[j - begin] = n . g_j v_j(p). The
// influence matrix needs only normal components, so the projection is done
// in the kernel's registers (no per-segment vector copied out).
void batch_each_normal(const SegmentBatch& b, std::size_t begin, std::size_t end, Vec3 p, Vec3 n, KernelCutoffs cut,
                       std::vector<double>& out);

// Semi-infinite vortex with the same core treatment (see semi_infinite_velocity).
Vec3 semi_infinite_velocity_cored(Vec3 start, Vec3 dir, Vec3 p, KernelCutoffs cut, double core2) noexcept;

// The batch kernel runs an AVX-512 body when the CPU has AVX-512F (8
// segments per step, fused multiply-adds, lane sums added at the end), else
// a portable loop: the two agree to round-off, not bit for bit (results on
// one machine never depend on the thread count). set_simd_kernels(false)
// forces the portable loop (tests, benchmarks).
bool simd_kernels_available() noexcept;
void set_simd_kernels(bool on) noexcept;
bool simd_kernels() noexcept;

// Floating-point operations of the batch kernel per segment, counting every
// add, multiply, sqrt and division as one (an FMA as two): 9 for r0, r1,
// r2; 9 cross product; 5 |c|^2; 10 |r1|^2, |r2|^2; 2 sqrt; 10 dot
// products; 3 for d1 |r2| - d2 |r1|; 5 |r0|^2; 2 core; 2 for |r1| |r2|
// times the denominator; 1 times Gamma; 1 division; 6 accumulation
// (relative cut-offs add 3 multiplies, not counted).
inline constexpr int kBatchFlopsPerSegment = 65;
// Square roots and divisions per segment (AVX-512: per lane of 8). They
// share one unit (BM_SqrtDivProbe), which bounds the kernel's rate.
inline constexpr int kBatchSqrtPerSegment = 2;
inline constexpr int kBatchDivPerSegment = 1;

}  // namespace vlmfig
