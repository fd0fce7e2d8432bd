// flapping.cpp - the decomposed Fourier lifting line for flapping (plunge).
#include "vlmfig/flapping.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "vlmfig/case.hpp"

namespace vlmfig {

namespace {
constexpr double kPi = std::numbers::pi;

void check(const FlappingOptions& o) {
  auto bad = [](const std::string& key, double v, const std::string& rule) {
    throw std::invalid_argument("flapping." + key + " = " + format_number(v) + ": " + rule);
  };
  if (!std::isfinite(o.aspect_ratio) || !(o.aspect_ratio > 0.0)) bad("aspect_ratio", o.aspect_ratio, "must be finite and > 0");
  if (!std::isfinite(o.mean_CL) || !(o.mean_CL > 0.0)) bad("mean_CL", o.mean_CL, "must be finite and > 0");
  if (!std::isfinite(o.parasitic_drag) || o.parasitic_drag < 0.0)
    bad("parasitic_drag", o.parasitic_drag, "must be finite and >= 0");
  if (o.fourier_terms < 3 || o.fourier_terms > 2001)
    bad("fourier_terms", o.fourier_terms, "must be within [3, 2001]");
  if (o.time_steps < 4 || o.time_steps > 100000) bad("time_steps", o.time_steps, "must be within [4, 100000]");
  if (o.control_points < 3 || o.control_points % 2 == 0)
    bad("control_points", o.control_points, "must be odd and >= 3 (symmetric, one at mid-span)");
  if (o.cycle != FlappingCycle::plunge)
    throw std::invalid_argument(std::string("flapping.cycle = \"") +
                                (o.cycle == FlappingCycle::linear_washout ? "linear_washout" : "optimum_twist") +
                                "\": not implemented yet (only \"plunge\"; docs/lifting-line.md, flapping)");
}
}  // namespace

FlappingResult solve_flapping(const FlappingOptions& o) {
  check(o);
  const int n = o.fourier_terms;
  const double A = o.aspect_ratio;
  const double mu = 2.0 * A / kPi;  // 4 b / (2 pi c), rectangle
  Eigen::MatrixXd m(n, n);
  Eigen::MatrixXd rhs(n, 2);  // columns: 1 (alpha_root), psi = |cos theta|
  for (int j = 0; j < n; ++j) {
    const double th = (j + 1) * kPi / (n + 1);
    for (int k = 0; k < n; ++k) {
      const int nn = k + 1;
      m(j, k) = std::sin(nn * th) * (mu + nn / std::sin(th));
    }
    rhs(j, 0) = 1.0;
    rhs(j, 1) = std::fabs(std::cos(th));
  }
  const Eigen::MatrixXd sol = m.partialPivLu().solve(rhs);
  const Eigen::VectorXd a = sol.col(0), d = sol.col(1);
  Eigen::VectorXd in = Eigen::VectorXd::Zero(n), nn = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < n; ++k) {
    const int q = k + 1;
    nn(k) = q;
    if (q % 2 == 1) in(k) = 2.0 * (((q + 1) / 2) % 2 == 0 ? 1.0 : -1.0) / (q * q - 4.0);
  }
  FlappingResult r;
  // Mean C_L = pi A a_1 alpha (the flapping term averages out).
  const double alpha = o.mean_CL / (kPi * A * a(0));
  // Mean C_Di = pi A alpha^2 sum n a_n^2 + <p^2> [pi A sum n d_n^2 + 2 pi A alpha sum n a_n d_n <p>/<p^2>
  //             - 2 A sum d_n I_n] with <p> = 0 over the sampled sine.
  const double fixed = kPi * A * alpha * alpha * (nn.array() * a.array().square()).sum();
  const double per_p2 = kPi * A * (nn.array() * d.array().square()).sum() - 2.0 * A * d.dot(in);
  const double p2 = (-o.parasitic_drag - fixed) / per_p2;  // <p^2> = p_hat^2 / 2
  if (!(p2 > 0.0))
    throw std::invalid_argument("flapping.parasitic_drag = " + format_number(o.parasitic_drag) +
                                ": no plunging amplitude gives mean CDi = -parasitic_drag at this mean_CL (the "
                                "flapping term " + format_number(per_p2) + " per unit <p^2> must be negative)");
  const double phat = std::sqrt(2.0 * p2);
  r.alpha_root_rad = alpha;
  r.flapping_amplitude = phat;
  r.rms_flapping_rate = phat / std::sqrt(2.0);
  r.induced_drag_factor = (nn.array() * a.array().square()).sum() / (a(0) * a(0)) - 1.0;
  r.lift_amplitude = kPi * A * d(0) * phat;
  double scl = 0.0, scd = 0.0, scp = 0.0;
  for (int s = 0; s < o.time_steps; ++s) {
    const double t = static_cast<double>(s) / o.time_steps;  // trapezoidal rule on a periodic function
    const double p = phat * std::sin(2.0 * kPi * t);
    const Eigen::VectorXd an = alpha * a + p * d;
    const double cl = kPi * A * an(0);
    const double cp = 2.0 * A * p * an.dot(in);
    const double cd = kPi * A * (nn.array() * an.array().square()).sum() - cp;
    r.time.push_back(t);
    r.CL.push_back(cl);
    r.CDi.push_back(cd);
    r.CPf.push_back(cp);
    r.flapping_rate.push_back(p);
    r.washout.push_back(0.0);
    scl += cl;
    scd += cd;
    scp += cp;
  }
  r.mean_CL = scl / o.time_steps;
  r.mean_CDi = scd / o.time_steps;
  r.mean_power_coefficient = scp / o.time_steps;
  r.ideal_propulsive_efficiency =
      (o.parasitic_drag + r.mean_CL * r.mean_CL * (1.0 + r.induced_drag_factor) / (kPi * A)) / r.mean_power_coefficient;
  return r;
}

FlappingOptions read_flapping_file(const std::string& path) {
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument("TOML syntax error at line " + std::to_string(e.source().begin.line) + ": " +
                                std::string(e.description()));
  }
  for (auto&& [k, v] : root) {
    (void)v;
    if (k != "flapping" && k != "title")
      throw std::invalid_argument(std::string(k.str()) + ": unknown key (a flapping case has [flapping] and title)");
  }
  const toml::table* t = root["flapping"].as_table();
  if (!t) throw std::invalid_argument("flapping: the [flapping] table is required");
  FlappingOptions o;
  auto number = [&](const std::string& key, const toml::node& n) {
    if (auto d = n.value_exact<double>()) return *d;
    if (auto i = n.value_exact<int64_t>()) return static_cast<double>(*i);
    throw std::invalid_argument("flapping." + key + ": must be a number");
  };
  auto integer = [&](const std::string& key, const toml::node& n) {
    if (auto i = n.value_exact<int64_t>(); i && *i >= -1000000000 && *i <= 1000000000) return static_cast<int>(*i);
    throw std::invalid_argument("flapping." + key + ": must be an integer");
  };
  for (auto&& [k, v] : *t) {
    const std::string key(k.str());
    if (key == "aspect_ratio") o.aspect_ratio = number(key, v);
    else if (key == "mean_CL") o.mean_CL = number(key, v);
    else if (key == "parasitic_drag") o.parasitic_drag = number(key, v);
    else if (key == "fourier_terms") o.fourier_terms = integer(key, v);
    else if (key == "control_points") o.control_points = integer(key, v);
    else if (key == "time_steps") o.time_steps = integer(key, v);
    else if (key == "cycle") {
      const auto c = v.value_exact<std::string>();
      if (!c) throw std::invalid_argument("flapping.cycle: must be a string");
      if (*c == "plunge") o.cycle = FlappingCycle::plunge;
      else if (*c == "linear_washout") o.cycle = FlappingCycle::linear_washout;
      else if (*c == "optimum_twist") o.cycle = FlappingCycle::optimum_twist;
      else
        throw std::invalid_argument("flapping.cycle = \"" + *c +
                                    "\": must be \"plunge\", \"linear_washout\" or \"optimum_twist\"");
    } else {
      throw std::invalid_argument("flapping." + key +
                                  ": unknown key (allowed: aspect_ratio mean_CL parasitic_drag cycle fourier_terms "
                                  "control_points time_steps)");
    }
  }
  check(o);
  return o;
}

std::string flapping_json(const FlappingOptions& o, const FlappingResult& r) {
  nlohmann::json j;
  j["schema"] = "vlmfig-flapping/1";
  j["cycle"] = o.cycle == FlappingCycle::plunge ? "plunge" : o.cycle == FlappingCycle::linear_washout ? "linear_washout" : "optimum_twist";
  j["aspect_ratio"] = o.aspect_ratio;
  j["parasitic_drag"] = o.parasitic_drag;
  j["fourier_terms"] = o.fourier_terms;
  j["time_steps"] = o.time_steps;
  j["ideal_propulsive_efficiency"] = r.ideal_propulsive_efficiency;
  j["mean_power_coefficient"] = r.mean_power_coefficient;
  j["rms_flapping_rate"] = r.rms_flapping_rate;
  j["mean_CL"] = r.mean_CL;
  j["mean_CDi"] = r.mean_CDi;
  j["alpha_root_deg"] = r.alpha_root_rad * 180.0 / kPi;
  j["flapping_amplitude"] = r.flapping_amplitude;
  j["lift_amplitude"] = r.lift_amplitude;
  j["fixed_wing_induced_drag_factor"] = r.induced_drag_factor;
  nlohmann::json steps = nlohmann::json::array();
  for (std::size_t i = 0; i < r.time.size(); ++i)
    steps.push_back({{"t_over_tau", r.time[i]},
                     {"CL", r.CL[i]},
                     {"CDi", r.CDi[i]},
                     {"CPf", r.CPf[i]},
                     {"flapping_rate", r.flapping_rate[i]},
                     {"washout", r.washout[i]}});
  j["time_steps_data"] = steps;
  return j.dump(2) + "\n";
}

}  // namespace vlmfig
