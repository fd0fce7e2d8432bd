// planform.hpp - leading/trailing-edge polylines, span, area, local chord.
//
// All lengths in ROOT CHORDS (the analysis nondimensionalises the case so the
// root trailing edge is at x = 1, as TOO.FOR hard-codes). Source: GEOM,
// FOUND, TEFIND of NASA CR-185572, App. B.
#pragma once

#include <vector>

#include "vlmfig/case.hpp"

namespace vlmfig {

struct PlanformGeometry {
  // delta: the 1990 construction below (GEOM). trapezoid / elliptic: the
  // edges are closed forms of y (le_tan, semi_span, tip_chord); the crank
  // vectors are empty and sweep_rad holds the root leading-edge angle.
  //   trapezoid: x_LE = y tan(Lambda), c = 1 - (1 - c_t) y / s
  //   elliptic:  c = sqrt(1 - (y/s)^2), x_LE = (1 - c) / 4 (straight
  //              unswept quarter-chord line x = 1/4)
  PlanformKind shape = PlanformKind::delta;
  double le_tan = 0.0;  // trapezoid: tan(Lambda_LE)
  // SWEEP(i): LE angle from the x axis, 90 deg - Lambda_i (rad).
  std::vector<double> sweep_rad;
  std::vector<double> le_crank_y;  // CRAN(i)
  std::vector<double> tweep_rad;   // TWEEP(i): TE sweep (rad)
  std::vector<double> te_crank_y;  // TRSPN(i)
  double tip_chord = 0.0;          // CT
  double notch_chord = 0.0;        // CN
  double dihedral_rad = 0.0;       // DI
  double semi_span = 0.0;          // BCROP / 2
  double span = 0.0;               // BCROP
  double area = 0.0;               // AIREA (both halves)
  double aspect_ratio = 0.0;       // AR
  double mean_chord = 0.0;         // area / span
  bool cranks_used = false;        // Model::leading_edge_cranks_used

  // FOUND: x of the leading edge at y (ALOSS) and its angle from the x axis
  // (XWEE). With cranks_used == false the listing's always-true test
  // selects the first segment for every y.
  double x_leading_edge(double y) const noexcept;
  double leading_edge_angle(double y) const noexcept;
  // TEFIND: x of the trailing edge behind x = 1 at y (EXTRA).
  double trailing_edge_extra(double y) const noexcept;
  // True planform edges (cranks always honoured), for area and checks.
  double true_x_leading_edge(double y) const noexcept;
  // Local chord 1 + trailing_edge_extra(y) - x_leading_edge(y) (root chords).
  double chord(double y) const noexcept;
};

// Throws std::invalid_argument on geometry that cannot be built; scale is
// 1/root_chord. trapezoid / elliptic take span, root_chord, tip_chord,
// leading_edge_sweep_deg[0] and dihedral_deg (validate() checks them).
PlanformGeometry make_planform(const Planform& p, const Model& m);

}  // namespace vlmfig
