// influence.hpp - influence-matrix assembly per trailing line; right-hand
// sides; induced velocities at the wake stations.
//
// Source: BIOTVEC, BIGSUB (NEVEN = 1 and 2), CNDNS4, CNDNS2 and the main
// program's B(I)=UINF*DSIN(ALPHA-DELTS(I))*DCOS(DI), NASA CR-185572 App. B.
//
// Horseshoe (K, I) = bound vortex left(K,I) -> right(K,I), a left leg from
// the wake end up the strip's left line to left(K,I), and a right leg from
// right(K,I) down the right line to the wake end. All horseshoes of a strip
// share the downstream part of their legs, so velocities are computed once
// per line segment and accumulated as suffix sums; the wing part (bound
// vortices and legs up to the trailing edge) is computed once and kept
// across wake iterations.
//
// Matrix entry (row = control point (L,J), column = horseshoe (K,I)), flat
// index k + nchord*i for both, is n(L,J) . v with
//   n = (cos DI sin d, sin DI cos d, -cos DI cos d),  d = DELTD(L,J).
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <span>
#include <vector>

#include "vlmfig/images.hpp"
#include "vlmfig/lattice.hpp"
#include "vlmfig/wake.hpp"

namespace vlmfig {

// Optional semi-infinite closure of every trailing line after its last node
// (Model::wake_semi_infinite); legacy: none (finite wake).
struct WakeClosure {
  bool enabled = false;
  Vec3 direction{1.0, 0.0, 0.0};  // unit vector
};

class InfluenceAssembler {
 public:
  InfluenceAssembler(const Lattice& lat, const ImageSet& images);
  Eigen::MatrixXd matrix(const Wake& wake, std::span<const double> deltd, double dihedral_rad,
                         const WakeClosure& closure) const;

 private:
  const Lattice* lat_;
  ImageSet images_;
  std::vector<Vec3> wing_;  // velocity at CP r of horseshoe c's wing part: r + n*c
};

// sin(alpha - DELTS) cos(DI) for every control point.
Eigen::VectorXd right_hand_side(std::span<const double> slopes_rad, double alpha_rad, double dihedral_rad);

// BIGSUB NEVEN = 2: induced velocity at every station point (see wake.hpp)
// from all segments and images with their circulation. Legacy
// (all_bound_vortices = false): only the last bound vortex contributes.
StationVelocities station_velocities(const Lattice& lat, const Wake& wake, const ImageSet& images,
                                     const Eigen::VectorXd& gamma, bool all_bound_vortices,
                                     const WakeClosure& closure);

// Induced velocity (no freestream) at arbitrary points from every segment
// and image with its circulation (all bound vortices), except the bound
// vortices (real, mirrored and ground images) of strip exclude_strip[q] for
// point q (-1: exclude none). Used by the reference suction analogy
// (Model::suction_from_near_field_thrust) at the strips' leading edges.
std::vector<Vec3> induced_velocities(const Lattice& lat, const Wake& wake, const ImageSet& images,
                                     const Eigen::VectorXd& gamma, const WakeClosure& closure,
                                     std::span<const Vec3> points, std::span<const int> exclude_strip);

// ---- Reference fast path (Model::variant == reference) -------------------
//
// The same vortex system as above, evaluated with the batch kernel
// (kernels.hpp: sqrt, structure of arrays). Results equal the scalar path to
// round-off; the legacy variant keeps the scalar path (bit-for-bit with the
// 1990 arithmetic). Two structural savings:
//  * the wing part of the matrix (bound vortices, legs up to the trailing
//    edge) is dotted with the normals once and kept; a wake iteration only
//    adds the wake part, which depends on the strip alone: column c of
//    strip i gets n_r . (v_left_line(i) - v_right_line(i));
//  * a right trailing line of strip i that coincides with the left line of
//    strip i+1 (the usual case: shared vortex-lattice edge, moved with the
//    same station velocities) is evaluated once; for the wake velocities the
//    two are one vortex with the difference of their circulations.

// Every vortex segment (with its images) and circulation of the system.
struct VortexSystem {
  SegmentBatch segments;             // finite segments with images
  std::vector<Vec3> closure_start;   // semi-infinite closures (with images)
  std::vector<Vec3> closure_dir;
  std::vector<double> closure_g;
  // Bound vortices of strip i (with images) are segments
  // [bound_begin[i], bound_begin[i+1]) (for exclude_strip).
  std::vector<std::size_t> bound_begin;
};

// all_bound_vortices = false: only the last bound vortex (Q5, legacy
// quirk, still selectable in the reference variant).
VortexSystem make_vortex_system(const Lattice& lat, const Wake& wake, const ImageSet& images,
                                const Eigen::VectorXd& gamma, bool all_bound_vortices, const WakeClosure& closure);

// Velocity at p of the whole system; core2 = squared vortex-core radius
// (0: none; Model::wake_vortex_core, kernels.hpp).
Vec3 system_velocity(const VortexSystem& s, Vec3 p, KernelCutoffs cut, double core2 = 0.0);

class FastInfluence {
 public:
  // `cut`: kInfluenceCutoffs (the listing's) or kRelativeCutoffs
  // (Model::kernel_cutoffs_relative).
  FastInfluence(const Lattice& lat, const ImageSet& images, std::span<const double> deltd, double dihedral_rad,
                KernelCutoffs cut = kInfluenceCutoffs);
  // Whether this assembler was built for these normals.
  bool matches(std::span<const double> deltd) const;
  // a is resized to N x N.
  void matrix(const Wake& wake, const WakeClosure& closure, Eigen::MatrixXd& a) const;

 private:
  const Lattice* lat_;
  ImageSet images_;
  std::vector<double> deltd_;
  KernelCutoffs cut_;
  std::vector<Vec3> normals_;
  Eigen::MatrixXd wing_;  // n_r . (wing part of horseshoe c)
};

// trailing_edge_only: only the stations at the trailing edge ([j][0], each
// line's first station; the strip downwash WI needs no more), each
// out[j] then of size 1; the same values as the full call's [j][0].
StationVelocities station_velocities_fast(const Lattice& lat, const Wake& wake, const ImageSet& images,
                                          const Eigen::VectorXd& gamma, bool all_bound_vortices,
                                          const WakeClosure& closure, double core_radius = 0.0,
                                          KernelCutoffs cut = kWakeCutoffs, bool trailing_edge_only = false);

std::vector<Vec3> induced_velocities_fast(const Lattice& lat, const Wake& wake, const ImageSet& images,
                                          const Eigen::VectorXd& gamma, const WakeClosure& closure,
                                          std::span<const Vec3> points, std::span<const int> exclude_strip,
                                          KernelCutoffs cut = kWakeCutoffs);

}  // namespace vlmfig
