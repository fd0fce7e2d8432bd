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
// Reference variant (docs/variants.md, Model::suction_from_near_field_thrust):
// the chordwise force on a thin plate is the leading-edge suction, so the
// strip's thrust is the chordwise Kutta-Joukowski force on its bound
// vortices, T_j = sum_k Gamma_kj (sin a + w_kj), w_kj the induced z velocity
// at the midpoint of bound vortex (k, j) from every vortex and image. Written
// in the report's form (eqs. 2.26-2.27) G_j (sin a - WI_j) with the
// Gamma-weighted mean downwash WI_j = -sum_k Gamma_kj w_kj / G_j. Summed over
// the wing T = L a - D_i (near field); slender theory C_T = pi A a^2 / 4.
// For a 2-D plate it is the exact suction pi c a^2 (the bound-bound
// interactions cancel in pairs). Options:
//   Model::vortex_moment_from_normal_force: CM_v from Cs (not Cs cos a);
//   Model::zero_alpha_limits: at sin a = 0, Kp = sum WEIGHT_j G1_j and
//   Kv = sum_j WEIGHT_j G1_j (1 - WI1_j) / sin(XWEE_j), from the solution
//   (G1, WI1) of the unit right-hand side d(rhs)/d(alpha) (the limits of
//   the ratios for an uncambered wing).
#pragma once

#include <Eigen/Dense>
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
};

struct Loads {
  double CL_potential = 0.0;
  double CL_vortex = 0.0;
  double CL = 0.0;
  double CM_potential = 0.0;
  double CM_vortex = 0.0;
  double CM = 0.0;
  double Kp = 0.0;
  double Kv = 0.0;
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
// bound vortex): the velocity the ground images induce at each bound-vortex
// midpoint, given with Model::potential_force_near_field in ground effect
// (empty: the free stream only, eq. 2.25). Then per bound vortex the normal
// force is
//   N = Gamma (V_x l_y - V_y l_x) / l_y,  V = (cos a, 0, sin a) + v,
// l = right - left, and CL_p = sum WEIGHT N cos a, Kp = sum WEIGHT N /
// (sin a cos a) (= the legacy forms when v = 0), CM_p with N for Gamma cos a.
Loads compute_loads(const Lattice& lat, const PlanformGeometry& g, const Eigen::VectorXd& gamma,
                    std::span<const double> wi, double alpha_rad, const MomentReference& ref,
                    const Model& m, const UnitSolution* unit = nullptr,
                    std::span<const Vec3> bound_velocity = {});

}  // namespace vlmfig
