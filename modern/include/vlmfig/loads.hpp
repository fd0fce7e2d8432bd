// loads.hpp - potential lift/moment, Kp; suction analogy, Kv; strip loads.
//
// Source: WLIFT, VORTEX, PPITCH, VPITCH of NASA CR-185572, App. B.
// Coefficients on the planform area S (both halves); CM positive nose-up on
// the reference chord CBAR about x = CMOM (body axes, root chords).
//   WEIGHT_j = 4 DELY_j / S
//   CL_p = sum WEIGHT_j Gamma cos^2 a             Kp = sum WEIGHT_j Gamma / sin a
//   CL_v = sum_j WEIGHT_j G_j cos a / sin(XWEE_j) (sin a - WI_j)
//   Kv   = CL_v / (sin^2 a cos a)
//   CM_p = sum WEIGHT_j Gamma cos a (CMOM - XCP)   (legacy: no / CBAR)
//   CM_v = sum_j WEIGHT_j G_j cos a / sin(XWEE_j) (sin a - WI_j) (CMOM - ALOSS_j) / CBAR
// with G_j = sum_L Gamma(L, j) and WI_j = -(w_j + w_{j+1})/2 from the
// induced z-velocity at the trailing-edge points of lines j and j+1.
//
// Reference variant (docs/variants.md):
//  * Model::potential_force_near_field: one Kutta-Joukowski force per bound
//    vortex, F = Gamma (V_inf + v) x l at its midpoint, v the velocity
//    induced there by every vortex and image (wing, wake, mirror, ground;
//    the segment itself excluded by the kernel's cutoff). Its body-z part
//    per unit span is the normal force N (CL_p = sum WEIGHT N cos a,
//    Kp = sum WEIGHT N / (sin a cos a)), minus its body-x part the
//    chordwise force T (CT_potential, the attached-flow thrust; AVL's
//    attached-flow lift is CN cos a + CT sin a). Without it: N = Gamma cos a,
//    the free stream only (eq. 2.25).
//  * Model::suction_from_leading_edge_singularity: the suction is that of
//    the leading-edge singularity alone, not the strip's whole chordwise
//    force (which with a deflected flap would count the flap's pressure
//    drag as suction). Near the leading edge the loading of a thin wing is
//    dCp = C sqrt((c - x)/x) (C = 4 A0 of thin-aerofoil theory). The inner
//    problem at the leading edge is two-dimensional, so the strip's first
//    chordwise vortex Gamma_1 relates to C as that of a 2-D flat plate on
//    the same chordwise lattice, whose C = 4 alpha is known:
//    C = 4 Gamma_1 / (c Gamma_1^2D), Gamma_1^2D the first vortex of the
//    plate of unit chord at unit alpha (flat_plate_first_vortex). (The
//    discrete first vortex is not the integral of the loading over its
//    panel: its ratio to it tends to sqrt(pi)/2 on uniform and pi/4 on
//    cosine lattices, which is why the plate is solved.) The suction per unit span, normal
//    to the leading edge of sweep Lambda (= 90 deg - XWEE), is, in units of
//    rho V^2, s = pi c C^2 / (16 cos^2 Lambda) (2-D: c_t = 2 pi A0^2, the
//    flat plate's c_l alpha; sweep by the independence principle: normal
//    chord c cos L, normal speed V cos L, normal incidence a / cos L). The
//    Polhamus vortex normal force is Cs = s (CL_v = sum WEIGHT Cs cos a).
//    The loading's regular terms (a flap's among them) enter Gamma_1 at a
//    higher order in the first panel's size than the singular term: a flap
//    changes the suction through the leading-edge loading alone.
//    Without it (Model::suction_from_near_field_thrust), the strip's thrust
//    is the chordwise Kutta-Joukowski force on its bound vortices,
//    T_j = sum_k Gamma_kj (sin a + w_kj) = G_j (sin a - WI_j), Cs = T_j /
//    sin(XWEE), WI_j the Gamma-weighted mean downwash.
//  * Model::vortex_lift_sign_follows_loading: the vortex force acts on the
//    suction side, i.e. with the sign of the leading-edge loading (C, or
//    G_j): at negative alpha the vortex sits on the lower surface and
//    CL_v = Kv sin a |sin a| cos a (Kv = CL_v / (sin a |sin a| cos a)).
//    Without it (1990, which never ran alpha < 0) the vortex lift is
//    positive for either sign of alpha.
// Options:
//   Model::vortex_moment_from_normal_force: CM_v from Cs (not Cs cos a);
//   Model::zero_alpha_limits: at sin a = 0, Kp = sum WEIGHT_j G1_j and
//   Kv from the solution G1 (and WI1) of the unit right-hand side
//   d(rhs)/d(alpha) (the limits of the ratios for an uncambered wing).
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <span>
#include <vector>

#include "vlmfig/lattice.hpp"
#include "vlmfig/model.hpp"
#include "vlmfig/planform.hpp"

namespace vlmfig {

struct StripLoad {
  double y = 0.0;          // strip centre (root chords)
  double width = 0.0;      // DELY
  double circulation = 0.0;  // G_j = sum of Gamma over the strip
  double downwash = 0.0;   // WI_j
  double kp = 0.0;         // YKAPE(j)
  double cl_vortex = 0.0;  // strip contribution to CL_v
  double normal_force = 0.0;    // sum over the strip of the potential normal force N per unit span
  double thrust = 0.0;          // sum over the strip of the chordwise force T per unit span (forward +)
  double le_singularity = 0.0;  // C of the leading-edge singularity (0 unless that suction model is on)
  // Vortex normal force per unit span Cs of the strip's leading edge,
  // before its sign (compute_loads; rescaled by the far-field suction
  // stage, suction.hpp), its sign, and its value for the unit-alpha solution
  // (Model::zero_alpha_limits at sin a = 0).
  double suction = 0.0;
  double suction_sign = 1.0;
  double suction_unit = 0.0;
  // Chordwise force per unit span kept in CL and CD (suction.hpp; forward +).
  double chordwise_force = 0.0;
};

// Leading-edge singularity of a strip from its first chordwise vortex
// (above): dCp -> C sqrt(c/x) as x -> 0.
struct LeadingEdgeSingularity {
  double C = 0.0;
};
LeadingEdgeSingularity leading_edge_singularity(double gamma_first, double chord, double flat_plate_gamma_first);

// First vortex of the discrete 2-D flat plate of unit chord at unit alpha
// with vortices and control points at the given chord fractions.
double flat_plate_first_vortex(std::span<const double> vortex_fraction, std::span<const double> control_fraction);

struct Loads {
  double CL_potential = 0.0;
  double CL_vortex = 0.0;
  double CL = 0.0;
  double CM_potential = 0.0;
  double CM_vortex = 0.0;
  double CM = 0.0;
  double Kp = 0.0;
  double Kv = 0.0;
  // Potential (attached-flow) normal and chordwise force coefficients from
  // the same bound-vortex forces (CT forward positive; with the free stream
  // only, CN = sum WEIGHT G cos a and CT = sum WEIGHT G sin a).
  double CN_potential = 0.0;
  double CT_potential = 0.0;
  // Edge forces and drag (suction.hpp apply_edge_forces, drag_coefficients).
  double CL_vortex_side = 0.0;  // Lamar's side-edge vortex lift (included in CL_vortex)
  double CM_vortex_side = 0.0;  // its moment (included in CM_vortex)
  double Kv_se = 0.0;           // CL_vortex_side / (sin a |sin a| cos a)
  double CT_suction = 0.0;      // leading-edge suction, its chordwise (thrust) component, forward +
  double CT_chordwise = 0.0;    // chordwise force kept in CL and CD, forward +
  double CDi = 0.0;             // near field: CN_potential sin a - CT_potential cos a
  double CDi_trefftz = 0.0;     // far field (Trefftz plane)
  double CD = 0.0;              // of the forces in CL (normal C_N and chordwise C_T): C_N sin a - C_T cos a
  std::optional<double> L_over_D;  // CL / CD; none where CD = 0 (alpha 0 of an uncambered wing)
  std::optional<double> e;         // CL_trefftz^2 / (pi A CDi_trefftz); none where CDi_trefftz = 0
  // Per bound vortex (flat index): the potential normal force N per unit
  // span (compute_loads), for the chordwise pressure force of tilted panels.
  std::vector<double> panel_normal_force;
  std::vector<StripLoad> strips;
};

struct MomentReference {
  double moment_x = 0.0;  // CMOM, root chords
  double chord = 1.0;     // CBAR, root chords
};

// Linearised solution for the alpha = 0 limits of Kp and Kv.
struct UnitSolution {
  Eigen::VectorXd gamma;   // solves A gamma = d(rhs)/d(alpha)
  std::vector<double> wi;  // its WI per strip
};

// `wi` has one entry per strip. `unit` is used only for Kp, Kv at sin a = 0
// with Model::zero_alpha_limits. `bound_velocity` (flat index, one per
// bound vortex): the velocity induced at each bound-vortex midpoint by
// every vortex and image, given with Model::potential_force_near_field
// (empty: the free stream only, eq. 2.25). Then per bound vortex
//   F = Gamma V x l,  V = (cos a, 0, sin a) + v,  l = right - left,
//   N = F_z / l_y,  T = -F_x / l_y,
// and CL_p = sum WEIGHT N cos a, Kp = sum WEIGHT N / (sin a cos a) (= the
// legacy forms when v = 0), CM_p with N for Gamma cos a.
Loads compute_loads(const Lattice& lat, const PlanformGeometry& g, const Eigen::VectorXd& gamma,
                    std::span<const double> wi, double alpha_rad, const MomentReference& ref,
                    const Model& m, const UnitSolution* unit = nullptr,
                    std::span<const Vec3> bound_velocity = {});

}  // namespace vlmfig
