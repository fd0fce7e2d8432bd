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

// `wi` has one entry per strip.
Loads compute_loads(const Lattice& lat, const PlanformGeometry& g, const Eigen::VectorXd& gamma,
                    std::span<const double> wi, double alpha_rad, const MomentReference& ref,
                    const Model& m);

}  // namespace vlmfig
