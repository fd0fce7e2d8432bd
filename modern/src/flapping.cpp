// flapping.cpp - the decomposed Fourier lifting line for flapping (plunge, linear
// washout, optimum twist; flapping.hpp, docs/lifting-line.md).
#include "vlmfig/flapping.hpp"

#include <Eigen/Dense>
#include <LBFGS.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "vlmfig/case.hpp"

namespace vlmfig {

namespace {
constexpr double kPi = std::numbers::pi;

const char* cycle_name(FlappingCycle c) {
  return c == FlappingCycle::plunge ? "plunge" : c == FlappingCycle::linear_washout ? "linear_washout" : "optimum_twist";
}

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
  if (o.control_points < 3 || o.control_points > 401 || o.control_points % 2 == 0)
    bad("control_points", o.control_points, "must be odd and within [3, 401] (symmetric, one at mid-span)");
}

// Half-span twist stations theta_k = k pi / (M - 1), k = 0 (tip) .. K = (M - 1)/2 (mid-span).
std::vector<double> station_thetas(int m) {
  std::vector<double> t;
  for (int k = 0; k <= (m - 1) / 2; ++k) t.push_back(k * kPi / (m - 1));
  return t;
}

// Twist basis function k at theta: linear washout |cos theta| (= |2z/b|), or
// the hat function of station k, linear in theta, symmetric about mid-span.
double basis(FlappingCycle cycle, const std::vector<double>& tk, std::size_t k, double th) {
  if (cycle == FlappingCycle::linear_washout) return std::fabs(std::cos(th));
  const double u = std::min(th, kPi - th);
  if (u >= tk[k] && u <= tk[k + 1]) return (tk[k + 1] - u) / (tk[k + 1] - tk[k]);
  if (k > 0 && u >= tk[k - 1] && u < tk[k]) return (u - tk[k - 1]) / (tk[k] - tk[k - 1]);
  return 0.0;
}

// The decomposed solution: A_n = a_n alpha + d_n p + sum_k c_nk x_k (c: the
// responses to minus each twist basis function, washout positive). At a given
// C_L the root angle is eliminated: A = A0(C_L, p) + G x.
struct Decomposition {
  double aspect = 0.0;
  Eigen::VectorXd a, d, in, w;  // w = pi A n (the loss weights)
  Eigen::MatrixXd c, g;
  Eigen::VectorXd e;  // d - a d_1 / a_1
  std::vector<double> theta_k;
};

Decomposition decompose(const FlappingOptions& o) {
  const int n = o.fourier_terms;
  const double A = o.aspect_ratio;
  const double mu = 2.0 * A / kPi;  // 4 b / (2 pi c), rectangle
  Decomposition dc;
  dc.aspect = A;
  dc.theta_k = station_thetas(o.control_points);
  const int nk = o.cycle == FlappingCycle::plunge ? 0 : o.cycle == FlappingCycle::linear_washout
                                                          ? 1
                                                          : static_cast<int>(dc.theta_k.size()) - 1;
  Eigen::MatrixXd m(n, n);
  Eigen::MatrixXd rhs(n, 2 + nk);  // columns: 1 (alpha_root), psi = |cos theta|, -basis_k
  for (int j = 0; j < n; ++j) {
    const double th = (j + 1) * kPi / (n + 1);
    for (int k = 0; k < n; ++k) {
      const int nn = k + 1;
      m(j, k) = std::sin(nn * th) * (mu + nn / std::sin(th));
    }
    rhs(j, 0) = 1.0;
    rhs(j, 1) = std::fabs(std::cos(th));
    for (int k = 0; k < nk; ++k) rhs(j, 2 + k) = -basis(o.cycle, dc.theta_k, static_cast<std::size_t>(k), th);
  }
  const Eigen::MatrixXd sol = m.partialPivLu().solve(rhs);
  dc.a = sol.col(0);
  dc.d = sol.col(1);
  dc.c = sol.rightCols(nk);
  dc.in = Eigen::VectorXd::Zero(n);
  dc.w = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < n; ++k) {
    const int q = k + 1;
    dc.w(k) = kPi * A * q;
    if (q % 2 == 1) dc.in(k) = 2.0 * (((q + 1) / 2) % 2 == 0 ? 1.0 : -1.0) / (q * q - 4.0);
  }
  dc.g = dc.c - dc.a * dc.c.row(0) / dc.a(0);
  dc.e = dc.d - dc.a * (dc.d(0) / dc.a(0));
  return dc;
}

Eigen::VectorXd base(const Decomposition& dc, double cl, double p) {
  return dc.a * (cl / (kPi * dc.aspect * dc.a(0))) + p * dc.e;
}

FlappingInstant instant(const Decomposition& dc, double cl, double p, const Eigen::VectorXd& x) {
  const Eigen::VectorXd an = base(dc, cl, p) + dc.g * x;
  FlappingInstant s;
  s.CL = kPi * dc.aspect * an(0);
  s.alpha_rad = (cl / (kPi * dc.aspect) - (x.size() ? dc.c.row(0).dot(x) : 0.0) - dc.d(0) * p) / dc.a(0);
  s.loss = an.dot(dc.w.cwiseProduct(an));
  s.bending = an.dot(dc.in);
  s.CPf = 2.0 * dc.aspect * p * s.bending;
  s.CDi = s.loss - s.CPf;
  return s;
}

// linear_washout: minimise L / B over the scalar Omega in closed form.
// A = P + G Omega: L = q0 + q1 Omega + q2 Omega^2, B = l0 + l1 Omega; the
// stationary condition q2 l1 Omega^2 + 2 q2 l0 Omega + (q1 l0 - q0 l1) = 0 has
// one root with B > 0 (L / B is convex there).
double washout_optimum(const Decomposition& dc, double cl, double p) {
  const Eigen::VectorXd pv = base(dc, cl, p);
  const Eigen::VectorXd gv = dc.g.col(0);
  const double q0 = pv.dot(dc.w.cwiseProduct(pv)), q1 = 2.0 * pv.dot(dc.w.cwiseProduct(gv)),
               q2 = gv.dot(dc.w.cwiseProduct(gv));
  const double l0 = pv.dot(dc.in), l1 = gv.dot(dc.in);
  if (l1 == 0.0) return -q1 / (2.0 * q2);
  const double qa = q2 * l1, qb = 2.0 * q2 * l0, qc = q1 * l0 - q0 * l1;
  const double disc = qb * qb - 4.0 * qa * qc;
  if (disc >= 0.0) {
    const double sq = std::sqrt(disc);
    // The two roots without cancellation.
    const double r1 = (-qb - std::copysign(sq, qb)) / (2.0 * qa);
    const double r2 = r1 != 0.0 ? qc / (qa * r1) : -qb / qa;
    for (double r : {r1, r2})
      if (l0 + l1 * r > 0.0) return r;
  }
  throw std::runtime_error("flapping: no linear-washout magnitude with a positive root bending moment at C_L = " +
                           format_number(cl) + ", p = " + format_number(p));
}

// optimum_twist: minimise L / B with L-BFGS (LBFGSpp). The objective is the
// change of L / B from a reference twist x_ref, relative to its value there,
// evaluated without cancellation: with A = A_ref + dA,
//   F - F_ref = [2 (W A_ref).dA + dA.W dA - F_ref I.dA] / (B_ref + I.dA),
// so that round-off is relative to the change, not to F (a sum of N
// weighted squares): the line search keeps making progress down to
// gradients near the round-off of the gradient itself. Variables y: x =
// x_ref + unit .* y, scaled by the loss Hessian's diagonal (2 G^T W G: the
// loss weights n make the tip stations' curvature 1e3 times the root's).
struct RatioObjective {
  const Decomposition& dc;
  Eigen::VectorXd a_ref, wa_ref, unit, x_ref;
  double f_ref = 0.0, b_ref = 0.0;
  RatioObjective(const Decomposition& d, const Eigen::VectorXd& p0, const Eigen::VectorXd& u) : dc(d), unit(u) {
    a_ref = p0;
  }
  // Re-centre at x (a_base: the twist-free coefficients A0(C_L, p)).
  bool centre(const Eigen::VectorXd& a_base, const Eigen::VectorXd& x) {
    x_ref = x;
    a_ref = a_base + dc.g * x;
    wa_ref = dc.w.cwiseProduct(a_ref);
    b_ref = a_ref.dot(dc.in);
    f_ref = a_ref.dot(wa_ref) / b_ref;
    return b_ref > 0.0 && std::isfinite(f_ref);
  }
  double operator()(const Eigen::VectorXd& y, Eigen::VectorXd& grad) const {
    const Eigen::VectorXd da = dc.g * unit.cwiseProduct(y);
    const double den = b_ref + da.dot(dc.in);
    if (!(den > 0.0)) {  // outside the admissible half-space: reject the step
      grad.setZero();
      return std::numeric_limits<double>::infinity();
    }
    const Eigen::VectorXd wda = dc.w.cwiseProduct(da);
    const double df = (2.0 * wa_ref.dot(da) + da.dot(wda) - f_ref * da.dot(dc.in)) / den;
    grad = unit.cwiseProduct(2.0 * (dc.g.transpose() * (wa_ref + wda)) - (f_ref + df) * (dc.g.transpose() * dc.in)) /
           (den * f_ref);
    return df / f_ref;
  }
};

// Convergence of the twist optimisation, on the gradient of the objective
// relative to L / B, per scaled variable: L-BFGS stops at kGradientTolerance,
// or when its line search finds no decrease (round-off); it is then
// restarted from the best point, re-centred, up to kRestarts times, and a
// gradient at or below kGradientAccept counts as converged (on the seed's
// grids at most 2 restarts). Against the closed-form stationary point of
// this quadratic-over-linear objective the cycle's efficiency agrees to
// 1e-15 (docs/lifting-line.md, "Flapping rows 2-3").
constexpr double kGradientTolerance = 1e-12;
constexpr double kGradientAccept = 1e-10;
constexpr int kRestarts = 20;
// The thrust balance's fixed point for p_hat: relative change between passes
// (3 passes on the seed's case; p_hat depends on itself only through what
// the twist basis cannot cancel of the flapping term).
constexpr double kThrustBalanceTolerance = 1e-12;

double optimise_twist(const Decomposition& dc, double cl, double p, Eigen::VectorXd& x, int& iterations) {
  const Eigen::VectorXd a_base = base(dc, cl, p);
  const Eigen::VectorXd unit =
      (dc.g.cwiseProduct(dc.g).transpose() * dc.w).cwiseSqrt().cwiseInverse() * std::sqrt(dc.w(0));
  RatioObjective f(dc, a_base, unit);
  if (!f.centre(a_base, x))
    throw std::runtime_error("flapping: the start of the twist optimisation has no positive root bending moment at "
                             "C_L = " + format_number(cl));
  LBFGSpp::LBFGSParam<double> param;
  param.epsilon = kGradientTolerance;
  param.epsilon_rel = 0.0;
  param.max_iterations = 2000;
  param.max_linesearch = 60;
  param.linesearch = LBFGSpp::LBFGS_LINESEARCH_BACKTRACKING_STRONG_WOLFE;
  LBFGSpp::LBFGSSolver<double, LBFGSpp::LineSearchBracketing> solver(param);
  Eigen::VectorXd grad(x.size());
  double gn = 0.0;
  for (int restart = 0; restart < kRestarts; ++restart) {
    Eigen::VectorXd y = Eigen::VectorXd::Zero(x.size());
    double fx = 0.0;
    try {
      iterations += solver.minimize(f, y, fx);
    } catch (const std::exception&) {
      // y holds the best point found (LBFGSpp updates it in place).
    }
    x = f.x_ref + unit.cwiseProduct(y);
    f.centre(a_base, x);
    f(Eigen::VectorXd::Zero(x.size()), grad);
    gn = grad.norm();
    if (gn <= kGradientAccept) break;
  }
  if (!(gn <= kGradientAccept))
    throw std::runtime_error("flapping: the twist optimisation (L-BFGS) did not converge at C_L = " +
                             format_number(cl) + ", p = " + format_number(p) + ": relative gradient norm " +
                             format_number(gn) + " > " + format_number(kGradientAccept));
  return gn;
}

// The plunge cycle (the seed's first row): alpha_root and p_hat in closed form.
FlappingResult solve_plunge(const FlappingOptions& o, const Decomposition& dc) {
  const double A = o.aspect_ratio;
  const Eigen::VectorXd& a = dc.a;
  const Eigen::VectorXd& d = dc.d;
  const Eigen::VectorXd nn = dc.w / (kPi * A);
  FlappingResult r;
  // Mean C_L = pi A a_1 alpha (the flapping term averages out).
  const double alpha = o.mean_CL / (kPi * A * a(0));
  // Mean C_Di = pi A alpha^2 sum n a_n^2 + <p^2> [pi A sum n d_n^2 + 2 pi A alpha sum n a_n d_n <p>/<p^2>
  //             - 2 A sum d_n I_n] with <p> = 0 over the sampled sine.
  const double fixed = kPi * A * alpha * alpha * (nn.array() * a.array().square()).sum();
  const double per_p2 = kPi * A * (nn.array() * d.array().square()).sum() - 2.0 * A * d.dot(dc.in);
  const double p2 = (-o.parasitic_drag - fixed) / per_p2;  // <p^2> = p_hat^2 / 2
  if (!(p2 > 0.0))
    throw std::invalid_argument("flapping.parasitic_drag = " + format_number(o.parasitic_drag) +
                                ": no plunging amplitude gives mean CDi = -parasitic_drag at this mean_CL (the "
                                "flapping term " + format_number(per_p2) + " per unit <p^2> must be negative)");
  const double phat = std::sqrt(2.0 * p2);
  r.alpha_root_rad = alpha;
  r.flapping_amplitude = phat;
  r.lift_amplitude = kPi * A * d(0) * phat;
  for (int s = 0; s < o.time_steps; ++s) {
    const double t = static_cast<double>(s) / o.time_steps;  // trapezoidal rule on a periodic function
    const double p = phat * std::sin(2.0 * kPi * t);
    const Eigen::VectorXd an = alpha * a + p * d;
    const double cl = kPi * A * an(0);
    const double cp = 2.0 * A * p * an.dot(dc.in);
    const double cd = an.dot(dc.w.cwiseProduct(an)) - cp;
    r.time.push_back(t);
    r.CL.push_back(cl);
    r.CDi.push_back(cd);
    r.CPf.push_back(cp);
    r.alpha.push_back(alpha);
    r.flapping_rate.push_back(p);
    r.washout.push_back(0.0);
  }
  return r;
}

// The twisting cycles: C_L(t) = mean_CL + C_LA sin(2 pi t) with the plunge
// cycle's C_LA; at each step the twist minimises L / B; p_hat from the thrust
// balance mean(L) - 2 A p_hat mean(sin B) = C_Dp, iterated to a fixed point
// (L and B depend on p only through what the twist basis cannot cancel).
FlappingResult solve_twisting(const FlappingOptions& o, const Decomposition& dc, double lift_amplitude,
                              double phat_start) {
  const double A = o.aspect_ratio;
  if (!(o.mean_CL - lift_amplitude > 0.0))
    throw std::invalid_argument("flapping.mean_CL = " + format_number(o.mean_CL) + ": the " + cycle_name(o.cycle) +
                                " cycle minimises the loss per unit root bending moment and needs C_L(t) > 0 over "
                                "the cycle; the plunge cycle's lift amplitude " + format_number(lift_amplitude) +
                                " is not below mean_CL (raise mean_CL or lower parasitic_drag)");
  const int steps = o.time_steps;
  const Eigen::Index nk = dc.g.cols();
  std::vector<Eigen::VectorXd> xs(static_cast<std::size_t>(steps), Eigen::VectorXd::Zero(nk));
  std::vector<FlappingInstant> st(static_cast<std::size_t>(steps));
  double phat = phat_start;
  bool started = false;
  int iterations = 0, passes = 0;
  double max_gradient = 0.0;
  for (;;) {
    ++passes;
    double sum_loss = 0.0, sum_sb = 0.0;
    max_gradient = 0.0;
    for (int s = 0; s < steps; ++s) {
      const double sn = std::sin(2.0 * kPi * s / steps);
      const double cl = o.mean_CL + lift_amplitude * sn, p = phat * sn;
      Eigen::VectorXd& x = xs[static_cast<std::size_t>(s)];
      if (o.cycle == FlappingCycle::linear_washout) {
        x(0) = washout_optimum(dc, cl, p);
      } else {
        if (!started) {  // start: cancel the flapping term at the stations
          for (Eigen::Index k = 0; k < nk; ++k) x(k) = p * std::fabs(std::cos(dc.theta_k[static_cast<std::size_t>(k)]));
        }
        max_gradient = std::max(max_gradient, optimise_twist(dc, cl, p, x, iterations));
      }
      st[static_cast<std::size_t>(s)] = instant(dc, cl, p, x);
      sum_loss += st[static_cast<std::size_t>(s)].loss;
      sum_sb += sn * st[static_cast<std::size_t>(s)].bending;
    }
    started = true;
    if (!(sum_sb > 0.0))
      throw std::runtime_error("flapping: the " + std::string(cycle_name(o.cycle)) +
                               " cycle's bending moment is not in phase with the flapping rate: no thrust");
    const double next = (o.parasitic_drag * steps + sum_loss) / (2.0 * A * sum_sb);
    const bool done = std::fabs(next - phat) <= kThrustBalanceTolerance * std::fabs(next);
    phat = next;
    if (done) break;
    if (passes >= 100)
      throw std::runtime_error("flapping: the thrust balance (p_hat) did not converge in 100 passes");
  }
  // The reported cycle at the converged amplitude (linear_washout: Omega
  // recomputed; optimum_twist: the last pass's twist, optimised at a p_hat
  // within 1e-13 of it).
  FlappingResult r;
  r.flapping_amplitude = phat;
  r.lift_amplitude = lift_amplitude;
  r.optimiser_iterations = iterations;
  r.thrust_balance_iterations = passes;
  r.max_relative_gradient = max_gradient;
  const double cla = kPi * A * dc.a(0);
  double sum_alpha = 0.0;
  for (int s = 0; s < steps; ++s) {
    const double t = static_cast<double>(s) / steps;
    const double sn = std::sin(2.0 * kPi * t);
    const double cl = o.mean_CL + lift_amplitude * sn, p = phat * sn;
    Eigen::VectorXd& x = xs[static_cast<std::size_t>(s)];
    if (o.cycle == FlappingCycle::linear_washout) x(0) = washout_optimum(dc, cl, p);
    const FlappingInstant in = instant(dc, cl, p, x);
    r.time.push_back(t);
    r.CL.push_back(in.CL);
    r.CDi.push_back(in.CDi);
    r.CPf.push_back(in.CPf);
    r.alpha.push_back(in.alpha_rad);
    r.flapping_rate.push_back(p);
    r.washout.push_back(x(0));
    r.objective.push_back(in.loss / in.bending);
    if (o.cycle == FlappingCycle::linear_washout) r.washout_ratio.push_back(cla * (x(0) - p) / cl);
    // The twist at the stations, mid-span (k = K, zero) to tip (k = 0).
    std::vector<double> tw;
    for (std::size_t k = dc.theta_k.size(); k-- > 0;) {
      if (o.cycle == FlappingCycle::linear_washout) tw.push_back(x(0) * std::fabs(std::cos(dc.theta_k[k])));
      else tw.push_back(static_cast<Eigen::Index>(k) < nk ? x(static_cast<Eigen::Index>(k)) : 0.0);
    }
    tw.front() = 0.0;  // mid-span: zero by construction (|cos(pi/2)| rounds to 6e-17)
    r.twist.push_back(tw);
    sum_alpha += in.alpha_rad;
  }
  r.alpha_root_rad = sum_alpha / steps;
  return r;
}
}  // namespace

FlappingInstant evaluate_flapping_instant(const FlappingOptions& o, double CL, double p,
                                          const std::vector<double>& twist) {
  check(o);
  const Decomposition dc = decompose(o);
  if (static_cast<Eigen::Index>(twist.size()) != dc.g.cols())
    throw std::invalid_argument("evaluate_flapping_instant: " + std::to_string(twist.size()) +
                                " twist values given, the " + cycle_name(o.cycle) + " cycle has " +
                                std::to_string(dc.g.cols()));
  const Eigen::VectorXd x = Eigen::Map<const Eigen::VectorXd>(twist.data(), static_cast<Eigen::Index>(twist.size()));
  return instant(dc, CL, p, x);
}

FlappingResult solve_flapping(const FlappingOptions& o) {
  check(o);
  FlappingOptions plunge = o;
  plunge.cycle = FlappingCycle::plunge;
  const Decomposition dp = decompose(plunge);
  FlappingResult r = solve_plunge(o, dp);
  if (o.cycle != FlappingCycle::plunge) {
    const Decomposition dc = decompose(o);
    r = solve_twisting(o, dc, r.lift_amplitude, r.flapping_amplitude);
  }
  const double A = o.aspect_ratio;
  const Eigen::VectorXd& a = dp.a;
  r.induced_drag_factor = a.dot(dp.w.cwiseProduct(a)) / (kPi * A * a(0) * a(0)) - 1.0;
  r.wing_lift_slope = kPi * A * a(0);
  double scl = 0.0, scd = 0.0, scp = 0.0, sp2 = 0.0;
  for (std::size_t s = 0; s < r.time.size(); ++s) {
    scl += r.CL[s];
    scd += r.CDi[s];
    scp += r.CPf[s];
    sp2 += r.flapping_rate[s] * r.flapping_rate[s];
  }
  const double nt = static_cast<double>(r.time.size());
  r.mean_CL = scl / nt;
  r.mean_CDi = scd / nt;
  r.mean_power_coefficient = scp / nt;
  r.rms_flapping_rate = std::sqrt(sp2 / nt);
  r.ideal_propulsive_efficiency =
      (o.parasitic_drag + r.mean_CL * r.mean_CL * (1.0 + r.induced_drag_factor) / (kPi * A)) / r.mean_power_coefficient;
  // The twist distribution at the half-span stations, mid-span to tip.
  const std::vector<double> tk = station_thetas(o.control_points);
  for (auto it = tk.rbegin(); it != tk.rend(); ++it) r.twist_z_over_b.push_back(0.5 * std::cos(*it));
  r.twist_z_over_b.front() = 0.0;  // cos(pi/2) rounds to 6e-17
  if (r.twist.empty()) r.twist.assign(r.time.size(), std::vector<double>(tk.size(), 0.0));  // plunge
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
  j["cycle"] = cycle_name(o.cycle);
  j["aspect_ratio"] = o.aspect_ratio;
  j["parasitic_drag"] = o.parasitic_drag;
  j["fourier_terms"] = o.fourier_terms;
  j["control_points"] = o.control_points;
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
  j["wing_lift_slope"] = r.wing_lift_slope;
  if (o.cycle != FlappingCycle::plunge) {
    j["thrust_balance_iterations"] = r.thrust_balance_iterations;
    if (o.cycle == FlappingCycle::optimum_twist) {
      j["optimiser"] = "L-BFGS (LBFGSpp)";
      j["optimiser_iterations"] = r.optimiser_iterations;
      j["max_relative_gradient"] = r.max_relative_gradient;
    }
  }
  j["twist_z_over_b"] = r.twist_z_over_b;
  nlohmann::json steps = nlohmann::json::array();
  for (std::size_t i = 0; i < r.time.size(); ++i) {
    nlohmann::json s = {{"t_over_tau", r.time[i]},
                        {"CL", r.CL[i]},
                        {"CDi", r.CDi[i]},
                        {"CPf", r.CPf[i]},
                        {"alpha_root_deg", r.alpha[i] * 180.0 / kPi},
                        {"flapping_rate", r.flapping_rate[i]},
                        {"washout", r.washout[i]}};
    nlohmann::json tw = nlohmann::json::array();
    for (double v : r.twist[i]) tw.push_back(v * 180.0 / kPi);
    s["twist_deg"] = tw;
    if (i < r.washout_ratio.size()) s["washout_ratio"] = r.washout_ratio[i];
    if (i < r.objective.size()) s["loss_per_bending"] = r.objective[i];
    steps.push_back(s);
  }
  j["time_steps_data"] = steps;
  return j.dump(2) + "\n";
}

}  // namespace vlmfig
