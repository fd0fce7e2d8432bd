// flapping.hpp - quasi-steady flapping of a rectangular wing in the
// decomposed Fourier lifting line (Phillips, Miller & Hunsaker, AIAA
// 2013-2921; reconstruction in ../shared/reference/lifting_line/README.md sec. 3).
//
// Prandtl's equation in Fourier form, theta with z/b = -cos(theta)/2:
//   sum_n A_n [mu + n / sin(theta)] sin(n theta) = alpha_root - Omega w(theta) + p psi(theta),
//   mu = 4 b / (C_La c) = 2 A / pi for a rectangle with C_La = 2 pi,
// A_n = a_n alpha - b_n Omega + d_n p (a_n, b_n, d_n: responses to 1, the
// washout w = |cos theta| and the flapping ψ = |cos theta|: rigid flapping
// about the root). C_L = pi A A_1; C_Pf = 2 A p sum A_n I_n,
// I_n = int_0^pi psi sin(n theta) sin(theta) d theta = 2 (-1)^((n+1)/2) / (n^2 - 4)
// (odd n); C_Di = pi A sum n A_n^2 - C_Pf. Collocation at theta_j = j pi/(N+1).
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
  int control_points = 39;  // M (twist control points of optimum_twist)
  int time_steps = 100;     // per cycle
};

struct FlappingResult {
  double ideal_propulsive_efficiency = 0.0;
  double mean_power_coefficient = 0.0;  // mean C_Pf
  double rms_flapping_rate = 0.0;       // p_hat_rms (non-dimensional p b / (2 V))
  double mean_CL = 0.0;
  double mean_CDi = 0.0;
  double alpha_root_rad = 0.0;
  double flapping_amplitude = 0.0;  // p_hat
  double lift_amplitude = 0.0;      // C_LA
  double induced_drag_factor = 0.0;  // kappa_D of the fixed wing
  std::vector<double> time;          // t / tau
  std::vector<double> CL, CDi, CPf, flapping_rate;
  std::vector<double> washout;       // Omega(t) (0 for plunge)
};

// Throws std::invalid_argument naming the [flapping] key, value and rule.
FlappingResult solve_flapping(const FlappingOptions& o);

// A flapping case file: [flapping] with the keys of FlappingOptions
// (cycle = "plunge" | "linear_washout" | "optimum_twist") and an optional
// title. Throws std::invalid_argument ("flapping.key = value: rule").
FlappingOptions read_flapping_file(const std::string& path);

// JSON document (schema vlmfig-flapping/1): the summary and, per time step,
// t/tau, CL, CDi, CPf, the flapping rate and the washout magnitude.
std::string flapping_json(const FlappingOptions& o, const FlappingResult& r);

}  // namespace vlmfig
