// flapping.hpp - quasi-steady flapping of a rectangular wing in the
// decomposed Fourier lifting line (Phillips, Miller & Hunsaker, AIAA
// 2013-2921; reconstruction in ../shared/reference/lifting_line/README.md
// sec. 3; the twisting cycles in docs/lifting-line.md, "Flapping rows 2-3").
//
// Prandtl's equation in Fourier form, theta with z/b = -cos(theta)/2:
//   sum_n A_n [mu + n / sin(theta)] sin(n theta) = alpha_root - t(theta) + p psi(theta),
//   mu = 4 b / (C_La c) = 2 A / pi for a rectangle with C_La = 2 pi,
// t the twist (washout positive: the product omega(z,t) Omega(t)), psi =
// |cos theta| the rigid flapping about the root. C_L = pi A A_1;
// C_Pf = 2 A p B with B = sum A_n I_n (the root bending moment per unit
// flapping rate), I_n = int_0^pi psi sin(n theta) sin(theta) d theta =
// 2 (-1)^((n+1)/2) / (n^2 - 4) (odd n); the wake loss L = pi A sum n A_n^2;
// C_Di = L - C_Pf. Collocation at theta_j = j pi/(N+1).
//
// Cycles (all with p(t) = p_hat sin(2 pi t / tau); p_hat set so that the
// cycle's mean C_Di = -C_Dp):
//   plunge          no twist, alpha_root constant (mean C_L = mean_CL).
//   linear_washout  t = Omega(t) |cos theta|; C_L(t) the plunge cycle's
//                   sinusoid; at each instant Omega minimises L / B (the
//                   wake loss per unit flapping power) at the given C_L and p
//                   (closed form: the stationary point of a quadratic over a
//                   linear function of Omega).
//   optimum_twist   t linear in theta between control points
//                   theta_k = k pi / (M - 1) (tips, mid-span and between; zero
//                   at mid-span, symmetric): (M - 1)/2 values per instant
//                   minimise the same ratio (L-BFGS, LBFGSpp).
#pragma once

#include <string>
#include <vector>

namespace vlmfig {

enum class FlappingCycle { plunge, linear_washout, optimum_twist };

struct FlappingOptions {
  double aspect_ratio = 14.0;
  double mean_CL = 0.6269;
  double parasitic_drag = 0.01;  // C_Dp; the cycle's mean C_Di = -C_Dp
  FlappingCycle cycle = FlappingCycle::plunge;
  int fourier_terms = 199;  // N
  int control_points = 39;  // M (twist control points of optimum_twist; output stations of every cycle)
  int time_steps = 100;     // per cycle
};

struct FlappingResult {
  double ideal_propulsive_efficiency = 0.0;
  double mean_power_coefficient = 0.0;  // mean C_Pf
  double rms_flapping_rate = 0.0;       // p_hat_rms (non-dimensional p b / (2 V))
  double mean_CL = 0.0;
  double mean_CDi = 0.0;
  double alpha_root_rad = 0.0;       // plunge: the constant root angle; twisting cycles: its cycle mean
  double flapping_amplitude = 0.0;  // p_hat
  double lift_amplitude = 0.0;      // C_LA
  double induced_drag_factor = 0.0;  // kappa_D of the fixed wing
  double wing_lift_slope = 0.0;      // C_La of the wing, pi A a_1
  std::vector<double> time;          // t / tau
  std::vector<double> CL, CDi, CPf, flapping_rate;
  std::vector<double> alpha;         // alpha_root(t), rad
  std::vector<double> washout;       // twist at the tip, rad (Omega(t) of linear_washout; 0 for plunge)
  // The twist distribution t(z, t) (washout positive, rad) per time step at
  // the stations twist_z_over_b (mid-span 0 to tip 0.5: the half-span
  // control points theta_k = k pi / (M - 1)).
  std::vector<double> twist_z_over_b;
  std::vector<std::vector<double>> twist;
  // linear_washout: C_La (Omega - p) / C_L at each step (the seed's 0.3487
  // when Omega cancels the rigid flapping term, omega = psi).
  std::vector<double> washout_ratio;
  // Twisting cycles: the objective L / B at each step; optimum_twist: the
  // norm of its gradient at the optimiser's answer (relative to the
  // objective, per variable scaled by the loss Hessian's diagonal), the
  // largest over the cycle, and the L-BFGS iterations.
  std::vector<double> objective;
  double max_relative_gradient = 0.0;
  int optimiser_iterations = 0;
  int thrust_balance_iterations = 0;  // fixed-point passes for p_hat (twisting cycles)
};

// Throws std::invalid_argument naming the [flapping] key, value and rule, and
// std::runtime_error if the optimiser or the thrust balance fails.
FlappingResult solve_flapping(const FlappingOptions& o);

// One instant of the decomposed lifting line: lift coefficient CL, flapping
// rate p and the cycle's twist parameters (plunge: none; linear_washout:
// {Omega}; optimum_twist: the (M - 1)/2 control-point values from the tip
// inwards), alpha_root solved for CL.
struct FlappingInstant {
  double alpha_rad = 0.0, CL = 0.0, CDi = 0.0, CPf = 0.0;
  double loss = 0.0;     // L = C_Di + C_Pf
  double bending = 0.0;  // B = C_Pf / (2 A p)
};
FlappingInstant evaluate_flapping_instant(const FlappingOptions& o, double CL, double p,
                                          const std::vector<double>& twist);

// A flapping case file: [flapping] with the keys of FlappingOptions
// (cycle = "plunge" | "linear_washout" | "optimum_twist") and an optional
// title. Throws std::invalid_argument ("flapping.key = value: rule").
FlappingOptions read_flapping_file(const std::string& path);

// JSON document (schema vlmfig-flapping/1): the summary and, per time step,
// t/tau, CL, CDi, CPf, alpha_root, the flapping rate, the tip washout and
// the twist distribution.
std::string flapping_json(const FlappingOptions& o, const FlappingResult& r);

}  // namespace vlmfig
