// suction.hpp - edge suction, vortex lift of the leading and side edges, and
// the drag: the stage after compute_loads (issue 23).
//
// Force bookkeeping (body axes, x aft, z up; C_T forward positive). The
// bound vortices' Kutta-Joukowski forces (loads.hpp) give a normal force
// C_N and a chordwise force C_T_potential. Of the chordwise force only the
// edge suction is what the suction analogy rotates; the rest is the
// pressure acting on tilted panels (a flap, camber), per bound vortex
// T_k = N_k dz/dx_k (the panel's normal force along its surface normal
// (-dz/dx, 0, 1)), and stays a chordwise force
// (Model::chordwise_force_in_lift_and_moment). With the chordwise force C_T
// that is kept:
//   CL = (C_N + C_N,vortex) cos a + C_T sin a,
//   CD = (C_N + C_N,vortex) sin a - C_T cos a,
// a sharp edge's vortex force C_N,vortex acting normal to the plate (its
// resultant with C_N is normal to the plate), a round edge keeping its
// suction as thrust (C_T includes it, no vortex force).
//
// Model::suction_total_from_far_field (Polhamus, NASA TN D-3767, and the
// report's ch. 2): the attached-flow force balance gives the total
// chordwise force of the wing from the far field,
//   C_T,far = (C_N sin a - CDi_trefftz) / cos a
// (D = N sin a - T cos a with D the Trefftz-plane induced drag), of which
// the tilted panels' pressure force is not suction:
//   C_T,suction = C_T,far - sum_k W T_k.
// For a flat delta this is Polhamus's Kv = (Kp - Ki Kp^2) / cos(Lambda)
// (with Ki = CDi / CL^2) to O(a^2). C_N (Kp) and CDi_trefftz (e) are
// integrals that converge on any lattice, so the total no longer depends on
// the panel shape as the sum of local edge forces does. The spanwise
// distribution is that of the strips' leading-edge suction (the
// singularity, loads.hpp; with it off, the strips' chordwise force): every
// strip's Cs_j is scaled by C_T,suction / sum_j W Cs_j cos(Lambda_j) (the
// suction's chordwise part is Cs cos Lambda, eq. 2.28).
//
// Model::side_edge_vortex_lift (Lamar, NASA TR R-428, TN D-7921): on a
// tip with chord the tip strip's horseshoe legs lie along the side edge;
// the leg segment between the strip's bound vortices m and m+1 carries the
// circulation G_m = sum_{k<=m} Gamma_k, and its Kutta-Joukowski force
// G_m (V x l) at its midpoint, V the free stream plus the velocity every
// vortex and image induces there (the collinear legs themselves are on the
// segment's line and induce nothing), has a spanwise (outward) part: the
// side-edge suction. The analogy turns it normal to the plate at the tip:
// C_N,se = sum_m 4 F_m / S, CL_vortex_side = C_N,se cos a,
// Kv_se = CL_vortex_side / (sin a |sin a| cos a), moment arm to the
// segment's midpoint. A pointed tip has legs of zero length there.
//
// Moments: every force about (x = CMOM, z = 0): a normal force N at x has
// N (CMOM - x), a chordwise (forward) force T at height z has -T z; the
// vortex force acts at the strip's leading edge (p. 31); divided by CBAR.
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <span>
#include <vector>

#include "vlmfig/images.hpp"
#include "vlmfig/lattice.hpp"
#include "vlmfig/loads.hpp"
#include "vlmfig/model.hpp"
#include "vlmfig/planform.hpp"

namespace vlmfig {

// Trefftz plane: the trailing legs at the trailing-edge points, projected
// along the free stream, as 2-D vortices (strip j: +G_j at te_right,
// -G_j at te_left; the port half mirrored, ground images with the opposite
// sign). Normal wash at each strip's projected midpoint:
//   CDi = (2 / S) sum_j G_j (-w_j . n_j) |ds_j|,  CL = (4 / S) sum_j G_j |ds_j|
// (both halves; |ds_j| the projected trailing-edge width, n_j its normal).
struct TrefftzPlane {
  double CDi = 0.0;
  double CL = 0.0;
};
TrefftzPlane trefftz_plane(const Lattice& lat, const PlanformGeometry& g, const Eigen::VectorXd& gamma,
                           double alpha_rad, const std::optional<GroundPlane>& ground);

// Midpoints of the tip strip's outboard leg segments on the wing (one per
// chordwise panel): where the side-edge force needs the induced velocity.
std::vector<Vec3> side_edge_points(const Lattice& lat);

struct EdgeForceInput {
  TrefftzPlane trefftz;
  double unit_cdi_trefftz = 0.0;             // of the unit-alpha solution (zero-alpha limits)
  std::span<const Vec3> side_edge_velocity;  // induced at side_edge_points (empty: no side edge)
  const Eigen::VectorXd* unit_gamma = nullptr;     // unit-alpha solution (zero-alpha limits), or none
  std::span<const Vec3> unit_side_edge_velocity;   // its induced velocity at side_edge_points
};

// The stage after compute_loads: drag for every model; with the switches
// above the far-field suction, the kept chordwise force, the side edge and
// the round edge (CL, CM, Kv and their parts rewritten).
void apply_edge_forces(Loads& L, const Lattice& lat, const PlanformGeometry& g, const Eigen::VectorXd& gamma,
                       double alpha_rad, const MomentReference& ref, const Model& m, const EdgeForceInput& in);

}  // namespace vlmfig
