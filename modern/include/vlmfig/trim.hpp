// trim.hpp - longitudinal trim with one flap, in and out of ground effect.
//
// For each height: the angle of attack alpha and the deflection delta of one
// flap that give CL = target and CM = 0 about the case's moment reference
// point ([reference] moment_x, chord). Newton's method on (alpha, delta) with
// a forward-difference Jacobian; every function value is one solve_point of
// the case (same model, lattice and wake options as `vlmfig run`). Other
// flaps stay at the first value of their deflection_deg.
//
// Refusals (TrimRefused, an InputError: the CLI exits with 2): the flap would
// need more than its travel (|delta| <= max_deflection_deg), alpha would
// leave (alpha_min_deg, alpha_max_deg), or the wing would touch the ground on
// the way to the trim point. Numerical failure (no convergence within
// max_iterations, singular Jacobian): AnalysisError (exit 1).
//
// Lift lost to trim: CL(alpha_trim, delta = 0) - target, the lift the trim
// deflection costs against the undeflected wing at the same alpha (positive:
// trimming costs lift, e.g. a trailing-edge-up elevon).
//
// Stability at the trim point (TrimPoint): dCL/dalpha, dCM/dalpha,
// dCM/dCL = CM_alpha / CL_alpha, the neutral point x_np = x_ref - c_ref
// CM_alpha / CN_alpha (where dCM/dalpha about it is zero: CM(x) = CM(x_ref) +
// CN (x - x_ref) / c_ref, CN = CL cos a + CD sin a the normal force),
// the static margin (x_np - x_ref) on the mean aerodynamic chord and on the
// root chord (positive: stable), and the flap's dCL/ddelta, dCM/ddelta.
//
// Diagnostics: with the environment variable VLMFIG_TRIM_TRACE set, every
// Newton iterate (alpha, delta, CL - target, CM) is printed to stderr.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "vlmfig/analysis.hpp"
#include "vlmfig/case.hpp"

namespace vlmfig {

class TrimRefused : public InputError {
 public:
  using InputError::InputError;
};

struct TrimRequest {
  double target_CL = 0.5;
  std::size_t flap = 0;  // index into Case::flaps
  // Heights h/b (nullopt: free air), in output order.
  std::vector<std::optional<double>> heights{std::nullopt};
  double cl_tolerance = 1e-6;  // |CL - target| at the solution
  double cm_tolerance = 1e-6;  // |CM| at the solution
  int max_iterations = 30;     // Newton iterations (each: 3 solves)
  double step_deg = 1e-3;      // finite-difference step of the Jacobian
  double max_step_deg = 10.0;  // largest Newton change per iteration, each variable
  double max_deflection_deg = 60.0;
  double alpha_min_deg = 0.0;  // open interval (alpha_min, alpha_max)
  double alpha_max_deg = 45.0;
};

struct TrimPoint {
  std::optional<double> height_over_span;
  double alpha_deg = 0.0;
  double deflection_deg = 0.0;
  double CL = 0.0, CM = 0.0, CL_potential = 0.0, CL_vortex = 0.0;
  double CL_untrimmed = 0.0;  // CL(alpha_deg, delta = 0)
  double CM_untrimmed = 0.0;  // CM(alpha_deg, delta = 0)
  double lift_lost = 0.0;     // CL_untrimmed - target
  // The undeflected wing at alpha_deg touches the ground: the three
  // *_untrimmed/lift_lost values are absent (JSON null, CSV empty).
  bool untrimmed_touches_ground = false;
  // Stability at the trim point, at its height: central differences of the
  // case's [derivatives] alpha_step_deg (delta held) and flap_step_deg
  // (alpha held), one-sided where the wing would touch the ground on one
  // side. Per degree; CM about the moment reference on the reference chord.
  double CL_alpha_per_deg = 0.0, CM_alpha_per_deg = 0.0;
  double CL_delta_per_deg = 0.0, CM_delta_per_deg = 0.0;  // the trim flap's control power
  double CN_alpha_per_deg = 0.0;  // of the body-axis normal force CL cos a + CD sin a
  double dCM_dCL = 0.0;           // CM_alpha / CL_alpha (delta fixed)
  // moment_x - CM_alpha / CN_alpha * reference chord (case units): dCM/dalpha
  // = 0 about it, as the moment transfers with the normal force; -dCM_dCL
  // differs from its margin by CL_alpha / CN_alpha (a few per cent at 10-20 deg).
  double neutral_point_x = 0.0;
  double static_margin_mac = 0.0;   // (neutral_point_x - moment_x) / mean aerodynamic chord
  double static_margin_root = 0.0;  // (neutral_point_x - moment_x) / root chord
  bool stability_one_sided = false;  // a difference was one-sided (ground)
  int iterations = 0;         // Newton iterations
  int solves = 0;             // solve_point calls, the untrimmed one included
  bool converged = false;
};

struct TrimResult {
  Variant variant = Variant::reference;
  std::string title;
  double target_CL = 0.0;
  std::size_t flap = 0;
  FlapEdge edge = FlapEdge::trailing;
  double moment_x = 0.0;
  double reference_chord = 1.0;
  double root_chord = 1.0;
  double mean_aerodynamic_chord = 1.0;  // (2 / S) * integral over the half span of c(y)^2 dy (case units)
  double alpha_step_deg = 0.5, flap_step_deg = 0.5;  // of the stability derivatives
  double cl_tolerance = 0.0, cm_tolerance = 0.0;
  std::vector<TrimPoint> points;
};

// The flap named by `spec`: an index ("0", "1", ...) or an edge ("trailing",
// "leading") when exactly one flap has that edge; "" = the only flap.
// Throws InputError naming the value and the rule.
std::size_t select_flap(const Case& c, const std::string& spec);

// One height; throws TrimRefused or AnalysisError (see above).
TrimPoint trim_point(const Case& c, const TrimRequest& req, std::optional<double> height_over_span);
TrimResult trim(const Case& c, const TrimRequest& req);
// Mean aerodynamic chord of the case's planform (case units):
// (2 / S) * integral from 0 to b/2 of c(y)^2 dy, S the planform area.
double mean_aerodynamic_chord(const Case& c);

inline constexpr const char* kTrimSchema = "vlmfig-trim/1";
std::string write_trim_json(const TrimResult& r);
std::string write_trim_csv(const TrimResult& r);
std::string write_trim_table(const TrimResult& r);
// The trim-schedule figure: plot::write_trim_svg (vlmfig/plot/study_plots.hpp).

}  // namespace vlmfig
