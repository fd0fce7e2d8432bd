// lifting_line_record.hpp - what the lifting-line engine adds to a point's
// result (analysis.hpp PointResult::lifting_line; writers.cpp).
#pragma once

#include <vector>

namespace vlmfig {

struct LiftingLineRecord {
  int sections_per_half = 0;  // [lattice] spanwise
  int iterations = 0;         // Newton steps after the linearised solution
  bool converged = false;
  double residual = 0.0;      // max_i |R_i| / dS_i at the end (a section-CL error)
  double CDi = 0.0;           // near field: Kutta-Joukowski on the bound segments, local velocity
  double CDi_trefftz = 0.0;   // Trefftz plane (far field)
  double CD_profile = 0.0;    // section polar CD, 0 without one
  double CL_linear = 0.0;     // the linearised (small-angle) solution Newton starts from
  // Right half, root to tip (the strips of the result).
  std::vector<double> section_cl;         // local lift coefficient (local dynamic pressure)
  std::vector<double> section_alpha_deg;  // effective angle of attack
  std::vector<double> chord;              // case units
};

}  // namespace vlmfig
