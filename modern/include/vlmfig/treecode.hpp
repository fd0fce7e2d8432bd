// treecode.hpp - the Biot-Savart sum of many straight vortex segments at
// many points in O(N log N): a particle-cluster barycentric Lagrange
// treecode (BLTC; L. Wang, S. Tlupova, R. Krasny, "A kernel-independent
// treecode based on barycentric Lagrange interpolation", J. Comput. Phys.
// 2020) adapted to segments (docs/performance.md, "Treecode").
//
// Far field only: a segment from A to B with circulation Gamma induces
//   v(p) = 1/(4 pi) Int_{-1}^{1} Gamma (B - A)/2 x (p - y(t)) / |p - y(t)|^3 dt,
// y(t) = (A + B)/2 + t (B - A)/2, which G-point Gauss-Legendre quadrature
// replaces by G vector charges q = Gamma (B - A) w_g / 2 at the nodes. The
// segments are sorted into an octree by midpoint (a box's extent covers the
// whole segments); a box with enough segments carries proxy charges at the
// tensor Chebyshev points (second kind, degree p per dimension; 1 point in a
// dimension in which the box is flat) obtained by barycentric Lagrange
// interpolation of the Gauss charges (a parent's from its children's: exact,
// the children's interpolation reproduces the parent's degree-p basis).
// The points go in batches of at most 32 (split like the segments); a batch
// of radius r_b uses a box's proxies when (radius + r_b) / R < theta (radius:
// half-diagonal of the extent; R: distance of the centres), which implies
// radius / |p - centre| < theta for each of its points, and when it is
// farther than the kernel's radius cut-off from the box; otherwise the box's
// children, and at a leaf (or a box without proxies in or below it) the
// exact segment kernel (batch_velocity, same cut-offs).
//
// Error: tests/unit/treecode_test.cpp checks
//   max_p |v_tree(p) - v_direct(p)| / max_p |v_direct(p)| <= 1e-8
// (kTreecodeTolerance) on ground-effect lattices, flat and rolled-up wakes;
// docs/performance.md ("Treecode") gives the measured errors of the
// performance cases (at most 5.8e-11 with the defaults).
//
// Not covered: the vortex core (Model::wake_vortex_core, on in the
// reference variant, changes the kernel in the far field); use_treecode()
// returns false with a core, and the callers keep the direct sum. The semi-infinite closures are summed
// directly by the callers (a few per trailing line).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "vlmfig/kernels.hpp"
#include "vlmfig/vec3.hpp"

namespace vlmfig {

struct TreecodeParams {
  double theta = 0.4;      // multipole acceptance: box radius / distance < theta
  int degree = 10;         // Chebyshev interpolation degree per dimension
  std::size_t leaf = 64;   // at most this many segments in a leaf
};

// The parameters the library uses (chosen in docs/performance.md).
inline constexpr TreecodeParams kTreecodeDefaults{};

// The error the defaults are tested to meet (relative to the largest
// velocity of the set of points; docs/performance.md).
inline constexpr double kTreecodeTolerance = 1.0e-8;

// Below this many point-segment pairs the direct sum is faster (measured
// crossover, docs/performance.md).
inline constexpr double kTreecodeMinPairs = 5.0e8;

// sum_j g_j v_j(p) over all segments of b, for every point: the same
// quantity as batch_velocity(b, 0, b.size(), p, cut) within the bound.
// Independent of the thread count (each point's sum runs in a fixed order).
// Throws std::invalid_argument unless 0 < theta < 1, 1 <= degree <= 30,
// leaf >= 1.
std::vector<Vec3> tree_velocities(const SegmentBatch& b, std::span<const Vec3> points, KernelCutoffs cut,
                                  const TreecodeParams& prm = kTreecodeDefaults);

// Whether the callers (system_velocities in influence.cpp) use the treecode
// for this many points and segments: treecode() on, no vortex core, and at
// least treecode_min_pairs() pairs.
bool use_treecode(std::size_t points, std::size_t segments, double core2) noexcept;

// set_treecode(false) forces the direct sum everywhere (tests, benchmarks);
// on by default. set_treecode_min_pairs changes the threshold (default
// kTreecodeMinPairs; 0: the treecode whenever it is on and there is no core).
void set_treecode(bool on) noexcept;
bool treecode() noexcept;
void set_treecode_min_pairs(double pairs) noexcept;
double treecode_min_pairs() noexcept;

}  // namespace vlmfig
