// trim.cpp - Newton trim on (alpha, delta); JSON/CSV/table writers (the SVG
// figure is plot/study_plots.cpp).
#include "vlmfig/trim.hpp"

#include <nlohmann/json.hpp>

#include "vlmfig/planform.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace vlmfig {
namespace {

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}
std::string num(double v) { return fmt("%.17g", v); }
std::string height_text(const std::optional<double>& h) { return h ? "at h/b = " + fmt("%g", *h) : "in free air"; }
const char* edge_name(FlapEdge e) { return e == FlapEdge::trailing ? "trailing" : "leading"; }

struct Eval {
  bool ok = false;
  Loads loads;
  std::string why;  // the InputError message when !ok (ground contact)
};

class Trimmer {
 public:
  Trimmer(const Case& c, const TrimRequest& r, std::optional<double> h) : c_(c), r_(r), h_(h) {
    base_.alpha_deg = 0.0;
    base_.height_over_span = h;
    for (const Flap& f : c.flaps) base_.flap_deflections_deg.push_back(f.deflection_deg.empty() ? 0.0 : f.deflection_deg.front());
  }

  Eval eval(double alpha, double delta) {
    OperatingPoint op = base_;
    op.alpha_deg = alpha;
    op.flap_deflections_deg[r_.flap] = delta;
    ++solves_;
    Eval e;
    try {
      e.loads = solve_point(c_, op).loads;
      e.ok = true;
    } catch (const InputError& err) {  // the wing touches the ground there
      e.why = err.what();
    }
    return e;
  }

  TrimPoint run() {
    const double a_lo = r_.alpha_min_deg + kAlphaMargin, a_hi = r_.alpha_max_deg - kAlphaMargin;
    const double d_max = r_.max_deflection_deg;
    const std::string where = "CL = " + fmt("%g", r_.target_CL) + " " + height_text(h_);
    const std::string flap = "flap " + std::to_string(r_.flap) + " (" + edge_name(c_.flaps[r_.flap].edge) + " edge)";

    // Start at alpha = 10 deg (or lower if the wing touches the ground there), delta = 0.
    double a = std::clamp(10.0, a_lo, a_hi), d = 0.0;
    Eval e = eval(a, d);
    while (!e.ok && a > 0.5) {
      a = std::max(a_lo, a / 2.0);
      e = eval(a, d);
    }
    if (!e.ok) throw TrimRefused("cannot trim " + where + ": the wing touches the ground even at alpha = " + fmt("%g", a) + " deg (" + e.why + ")");

    TrimPoint tp;
    tp.height_over_span = h_;
    int ground_limited = 0;  // consecutive iterations whose full step hit the ground
    // Finite-difference step; widened (x10, up to kMaxStepDeg) when no step
    // along the Newton direction reduces the residual: a relaxed wake whose
    // pass count changes with alpha makes CL and CM jump by small amounts,
    // and a wider difference sees the trend through the jumps.
    double fd_step = r_.step_deg;
    for (int it = 0;; ++it) {
      const double f0 = e.loads.CL - r_.target_CL, f1 = e.loads.CM;
      if (std::getenv("VLMFIG_TRIM_TRACE"))
        std::fprintf(stderr, "trim %d: alpha %.6f delta %.6f dCL %.3e CM %.3e\n", it, a, d, f0, f1);
      if (std::abs(f0) < r_.cl_tolerance && std::abs(f1) < r_.cm_tolerance) {
        tp.converged = true;
        tp.iterations = it;
        break;
      }
      if (it == r_.max_iterations)
        throw AnalysisError("trim of " + where + " did not converge in " + std::to_string(it) +
                            " Newton iterations (|CL - target| = " + fmt("%.3g", std::abs(f0)) + ", |CM| = " +
                            fmt("%.3g", std::abs(f1)) + ")");
      // Forward differences (backward where the forward point is out of range or on the ground).
      double J[2][2];
      for (int v = 0; v < 2; ++v) {
        double h = fd_step;
        const double x = v == 0 ? a : d, hi = v == 0 ? a_hi : d_max;
        if (x + h > hi) h = -h;
        Eval p = v == 0 ? eval(a + h, d) : eval(a, d + h);
        if (!p.ok) {
          h = -h;
          p = v == 0 ? eval(a + h, d) : eval(a, d + h);
        }
        if (!p.ok) throw TrimRefused("cannot trim " + where + ": the wing touches the ground next to alpha = " + fmt("%.4g", a) + " deg, delta = " + fmt("%.4g", d) + " deg (" + p.why + ")");
        J[0][v] = (p.loads.CL - e.loads.CL) / h;
        J[1][v] = (p.loads.CM - e.loads.CM) / h;
      }
      const double det = J[0][0] * J[1][1] - J[0][1] * J[1][0];
      const double scale = std::abs(J[0][0] * J[1][1]) + std::abs(J[0][1] * J[1][0]);
      // det small against its terms: the flap moves CL and CM in the ratio alpha does.
      if (!(std::abs(det) > 1e-12 * scale) || !std::isfinite(det))
        throw AnalysisError("trim of " + where + ": singular Jacobian at alpha = " + fmt("%.4g", a) +
                            " deg, delta = " + fmt("%.4g", d) + " deg (" + flap + " changes CL and CM like alpha does)");
      const double da = -(J[1][1] * f0 - J[0][1] * f1) / det;
      const double dd = -(-J[1][0] * f0 + J[0][0] * f1) / det;
      // Linear estimate of the solution: refuse if it is out of range from a point already on the bound.
      const double a_est = a + da, d_est = d + dd;
      const auto on = [](double x, double b) { return std::abs(x - b) < 1e-12 * std::max(1.0, std::abs(b)); };
      if ((d_est > d_max && on(d, d_max)) || (d_est < -d_max && on(d, -d_max)))
        throw TrimRefused("cannot trim " + where + ": " + flap + " would need delta = " + fmt("%.3g", d_est) +
                          " deg (linear estimate at alpha = " + fmt("%.2f", a) + " deg), beyond its travel of +-" +
                          fmt("%g", d_max) + " deg");
      if ((a_est > a_hi && on(a, a_hi)) || (a_est < a_lo && on(a, a_lo)))
        throw TrimRefused("cannot trim " + where + ": alpha would be " + fmt("%.3g", a_est) +
                          " deg (linear estimate at delta = " + fmt("%.2f", d) + " deg), outside (" +
                          fmt("%g", r_.alpha_min_deg) + ", " + fmt("%g", r_.alpha_max_deg) + ") deg");
      // Limited step, clamped into the box; backtracking (halving) while the
      // wing would touch the ground or the residual phi = dCL^2 + CM^2 does
      // not decrease (Armijo, Newton direction: dphi/dt = -2 phi).
      const double lim = std::max({1.0, std::abs(da) / r_.max_step_deg, std::abs(dd) / r_.max_step_deg});
      const double phi = f0 * f0 + f1 * f1;
      double t = 1.0 / lim;
      Eval next;
      std::string touch;
      bool ground_hit = false, accepted = false;
      double na = a, nd = d;
      for (int k = 0; k < kBacktracks; ++k, t /= 2.0) {
        na = std::clamp(a + t * da, a_lo, a_hi);
        nd = std::clamp(d + t * dd, -d_max, d_max);
        next = eval(na, nd);
        if (!next.ok) {
          touch = next.why;
          ground_hit = true;
          continue;
        }
        const double g0 = next.loads.CL - r_.target_CL, g1 = next.loads.CM;
        if (g0 * g0 + g1 * g1 <= (1.0 - 1e-4 * t) * phi) {
          accepted = true;
          break;
        }
      }
      if (!accepted && ground_hit && !next.ok)
        throw TrimRefused("cannot trim " + where + ": the wing would touch the ground (" + touch + ")");
      if (!accepted && fd_step * 10.0 <= kMaxStepDeg * (1.0 + 1e-12)) {
        fd_step *= 10.0;  // same point, wider Jacobian
        continue;
      }
      if (!accepted)
        throw AnalysisError("trim of " + where + " stalled at alpha = " + fmt("%.3f", a) + " deg, delta = " +
                            fmt("%.3f", d) + " deg with CL = " + fmt("%.4f", e.loads.CL) + ", CM = " +
                            fmt("%.2e", e.loads.CM) + " (no step reduces the residual: the target may be beyond the "
                            "trimmed CL this flap reaches at this height, or CL and CM jump with the relaxed wake's "
                            "pass count; a flat wake or a larger [wake] max_iterations may help)");
      ground_limited = ground_hit ? ground_limited + 1 : 0;
      if (ground_limited >= kGroundPatience)
        throw TrimRefused("cannot trim " + where + ": the wing would touch the ground before reaching the trim point (at alpha = " +
                          fmt("%.2f", na) + " deg, delta = " + fmt("%.2f", nd) + " deg: " + touch + ")");
      a = na;
      d = nd;
      e = next;
    }
    tp.alpha_deg = a;
    tp.deflection_deg = d;
    tp.CL = e.loads.CL;
    tp.CM = e.loads.CM;
    tp.CL_potential = e.loads.CL_potential;
    tp.CL_vortex = e.loads.CL_vortex;
    const Eval u = eval(a, 0.0);
    if (u.ok) {
      tp.CL_untrimmed = u.loads.CL;
      tp.CM_untrimmed = u.loads.CM;
      tp.lift_lost = u.loads.CL - r_.target_CL;
    } else {
      tp.untrimmed_touches_ground = true;
    }
    stability(tp, a, d, e.loads);
    tp.solves = solves_;
    return tp;
  }

  // Central differences about the trim point (one-sided next to the ground).
  // The normal-force slope is also taken: the moment transfers with the
  // body-axis normal force CN = CL cos a + CD sin a (loads.cpp: normal force
  // times the arm to moment_x), so the point about which CM does not change
  // with alpha is x_ref - c_ref CM_alpha / CN_alpha.
  void stability(TrimPoint& tp, double a, double d, const Loads& at) {
    double dcn = 0.0;
    const auto cn = [](const Loads& l, double alpha_deg) {
      const double r = alpha_deg * 3.14159265358979323846 / 180.0;
      return l.CL * std::cos(r) + l.CD * std::sin(r);
    };
    const auto diff = [&](bool alpha, double h, double& dcl, double& dcm) {
      const Eval p = alpha ? eval(a + h, d) : eval(a, d + h);
      const Eval m = alpha ? eval(a - h, d) : eval(a, d - h);
      if (p.ok && m.ok) {
        dcl = (p.loads.CL - m.loads.CL) / (2 * h);
        dcm = (p.loads.CM - m.loads.CM) / (2 * h);
        if (alpha) dcn = (cn(p.loads, a + h) - cn(m.loads, a - h)) / (2 * h);
        return;
      }
      const Eval& q = p.ok ? p : m;
      if (!q.ok)
        throw TrimRefused("trim at " + height_text(h_) + ": the wing touches the ground on both sides of the trim point "
                          "within " + fmt("%g", h) + " deg (no stability derivative): " + p.why);
      const double s = p.ok ? h : -h;
      dcl = (q.loads.CL - at.CL) / s;
      dcm = (q.loads.CM - at.CM) / s;
      if (alpha) dcn = (cn(q.loads, a + s) - cn(at, a)) / s;
      tp.stability_one_sided = true;
    };
    diff(true, c_.derivatives.alpha_step_deg, tp.CL_alpha_per_deg, tp.CM_alpha_per_deg);
    diff(false, c_.derivatives.flap_step_deg, tp.CL_delta_per_deg, tp.CM_delta_per_deg);
    tp.dCM_dCL = tp.CM_alpha_per_deg / tp.CL_alpha_per_deg;
    const double cref = c_.reference.chord.value_or(c_.planform.root_chord);
    tp.CN_alpha_per_deg = dcn;
    tp.neutral_point_x = c_.reference.moment_x - tp.CM_alpha_per_deg / dcn * cref;
    tp.static_margin_mac = (tp.neutral_point_x - c_.reference.moment_x) / mean_aerodynamic_chord(c_);
    tp.static_margin_root = (tp.neutral_point_x - c_.reference.moment_x) / c_.planform.root_chord;
  }

 private:
  static constexpr double kAlphaMargin = 1e-3;  // deg: the alpha interval is open
  static constexpr int kGroundPatience = 6;
  static constexpr double kMaxStepDeg = 1.0;  // widest finite-difference step
  static constexpr int kBacktracks = 12;  // smallest step 2^-11 of the Newton step
  const Case& c_;
  const TrimRequest& r_;
  std::optional<double> h_;
  OperatingPoint base_;
  int solves_ = 0;
};

}  // namespace

std::size_t select_flap(const Case& c, const std::string& spec) {
  if (c.flaps.empty()) throw InputError("--flap: the case has no [[flaps]]; trim needs a flap");
  if (spec.empty()) {
    if (c.flaps.size() == 1) return 0;
    throw InputError("--flap: the case has " + std::to_string(c.flaps.size()) +
                     " flaps; name one by index (0 to " + std::to_string(c.flaps.size() - 1) + ") or by edge");
  }
  if (spec == "trailing" || spec == "leading") {
    const FlapEdge want = spec == "trailing" ? FlapEdge::trailing : FlapEdge::leading;
    std::size_t found = c.flaps.size(), n = 0;
    for (std::size_t i = 0; i < c.flaps.size(); ++i)
      if (c.flaps[i].edge == want) {
        found = i;
        ++n;
      }
    if (n != 1)
      throw InputError("--flap " + spec + ": " + std::to_string(n) + " flaps have edge = \"" + spec +
                       "\"; the edge names a flap only if exactly one has it (use an index)");
    return found;
  }
  const bool digits = std::all_of(spec.begin(), spec.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
  if (!digits || spec.size() > 6)
    throw InputError("--flap " + spec + ": must be a flap index (0, 1, ...) or \"trailing\" or \"leading\"");
  const std::size_t i = std::stoul(spec);
  if (i >= c.flaps.size())
    throw InputError("--flap " + spec + ": index out of range (the case has " + std::to_string(c.flaps.size()) +
                     " flaps, 0 to " + std::to_string(c.flaps.size() - 1) + ")");
  return i;
}

TrimPoint trim_point(const Case& c, const TrimRequest& req, std::optional<double> h) {
  if (req.flap >= c.flaps.size()) throw InputError("trim: flap index " + std::to_string(req.flap) + " out of range");
  if (!std::isfinite(req.target_CL)) throw InputError("--cl: must be a finite number");
  if (h && !(*h > 0.0 && std::isfinite(*h)))
    throw InputError("--height-over-span " + fmt("%g", *h) + ": must be > 0 (or \"free\")");
  if (!(req.max_deflection_deg > 0.0) || !(req.alpha_max_deg - req.alpha_min_deg > 0.01))
    throw InputError("trim: empty deflection or alpha range");
  Trimmer t(c, req, h);
  return t.run();
}

double mean_aerodynamic_chord(const Case& c) {
  const PlanformGeometry g = make_planform(c.planform, c.model);
  // Composite Simpson on 4096 intervals of the half span: exact for the
  // quadratic c^2 of a straight-tapered part, error O(h^2) at a crank's kink
  // (about 1e-8 relative), and 1e-6 relative for the elliptic chord's
  // square-root end.
  constexpr int n = 4096;
  const double s = g.semi_span, h = s / n;
  double a1 = 0.0, a2 = 0.0;
  for (int i = 0; i <= n; ++i) {
    const double y = std::min(s, i * h);
    const double ch = 1.0 + g.trailing_edge_extra(y) - g.true_x_leading_edge(y);
    const double w = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    a1 += w * ch;
    a2 += w * ch * ch;
  }
  return a2 / a1 * c.planform.root_chord;  // (2/S) int c^2 = int c^2 / int c (half span)
}

TrimResult trim(const Case& c, const TrimRequest& req) {
  TrimResult r;
  r.variant = c.model.variant;
  r.title = c.title;
  r.target_CL = req.target_CL;
  r.flap = req.flap;
  r.edge = req.flap < c.flaps.size() ? c.flaps[req.flap].edge : FlapEdge::trailing;
  r.moment_x = c.reference.moment_x;
  r.reference_chord = c.reference.chord.value_or(c.planform.root_chord);
  r.root_chord = c.planform.root_chord;
  r.mean_aerodynamic_chord = mean_aerodynamic_chord(c);
  r.alpha_step_deg = c.derivatives.alpha_step_deg;
  r.flap_step_deg = c.derivatives.flap_step_deg;
  r.cl_tolerance = req.cl_tolerance;
  r.cm_tolerance = req.cm_tolerance;
  for (const auto& h : req.heights) r.points.push_back(trim_point(c, req, h));
  return r;
}

namespace {
void require_finite(const nlohmann::json& j, const std::string& path) {
  if (j.is_number_float() && !std::isfinite(j.get<double>()))
    throw std::runtime_error("non-finite value in the trim result at " + path + "; no output written");
  if (j.is_object())
    for (auto it = j.begin(); it != j.end(); ++it) require_finite(*it, path + "." + it.key());
  if (j.is_array())
    for (std::size_t i = 0; i < j.size(); ++i) require_finite(j[i], path + "[" + std::to_string(i) + "]");
}

nlohmann::json trim_to_json(const TrimResult& r) {
  using nlohmann::json;
  json j;
  j["schema"] = kTrimSchema;
  j["title"] = r.title;
  j["variant"] = std::string(to_string(r.variant));
  j["target_CL"] = r.target_CL;
  j["flap"] = {{"index", r.flap}, {"edge", edge_name(r.edge)}};
  j["reference"] = {{"moment_x", r.moment_x},
                    {"chord", r.reference_chord},
                    {"axes", "body: x aft from apex along root chord, z up; CM positive nose-up"}};
  j["tolerance"] = {{"CL", r.cl_tolerance}, {"CM", r.cm_tolerance}};
  j["stability"] = {{"root_chord", r.root_chord},
                    {"mean_aerodynamic_chord", r.mean_aerodynamic_chord},
                    {"alpha_step_deg", r.alpha_step_deg},
                    {"flap_step_deg", r.flap_step_deg},
                    {"definition",
                     "at the trim point and height: dCM/dCL = CM_alpha / CL_alpha (delta fixed); neutral point x_np = "
                     "moment_x - CM_alpha / CN_alpha * reference chord (CN = CL cos a + CD sin a, the force the moment "
                     "transfers with: dCM/dalpha = 0 about x_np); static margin (x_np - moment_x) / chord, positive stable; "
                     "central differences (one-sided next to the ground)"}};
  j["lift_lost_definition"] = "CL at alpha_deg with the trim flap at 0 deg, minus target_CL";
  json pts = json::array();
  for (const TrimPoint& p : r.points) {
    json o;
    o["height_over_span"] = p.height_over_span ? json(*p.height_over_span) : json(nullptr);
    o["alpha_deg"] = p.alpha_deg;
    o["deflection_deg"] = p.deflection_deg;
    o["CL"] = p.CL;
    o["CM"] = p.CM;
    o["CL_potential"] = p.CL_potential;
    o["CL_vortex"] = p.CL_vortex;
    o["CL_untrimmed"] = p.untrimmed_touches_ground ? json(nullptr) : json(p.CL_untrimmed);
    o["CM_untrimmed"] = p.untrimmed_touches_ground ? json(nullptr) : json(p.CM_untrimmed);
    o["lift_lost"] = p.untrimmed_touches_ground ? json(nullptr) : json(p.lift_lost);
    o["CL_alpha_per_deg"] = p.CL_alpha_per_deg;
    o["CM_alpha_per_deg"] = p.CM_alpha_per_deg;
    o["CN_alpha_per_deg"] = p.CN_alpha_per_deg;
    o["dCM_dCL"] = p.dCM_dCL;
    o["neutral_point_x"] = p.neutral_point_x;
    o["static_margin_mac"] = p.static_margin_mac;
    o["static_margin_root_chord"] = p.static_margin_root;
    o["CL_delta_per_deg"] = p.CL_delta_per_deg;
    o["CM_delta_per_deg"] = p.CM_delta_per_deg;
    o["stability_one_sided"] = p.stability_one_sided;
    o["iterations"] = p.iterations;
    o["solves"] = p.solves;
    o["converged"] = p.converged;
    pts.push_back(o);
  }
  j["points"] = pts;
  require_finite(j, "trim");
  return j;
}
}  // namespace

std::string write_trim_json(const TrimResult& r) { return trim_to_json(r).dump(2) + "\n"; }

std::string write_trim_csv(const TrimResult& r) {
  trim_to_json(r);  // finiteness check
  std::ostringstream os;
  os << "height_over_span,alpha_deg,deflection_deg,CL,CM,CL_potential,CL_vortex,CL_untrimmed,CM_untrimmed,lift_lost,"
        "CL_alpha_per_deg,CM_alpha_per_deg,CN_alpha_per_deg,dCM_dCL,neutral_point_x,static_margin_mac,static_margin_root_chord,"
        "CL_delta_per_deg,CM_delta_per_deg,stability_one_sided,iterations,solves,converged\n";
  for (const TrimPoint& p : r.points) {
    const bool u = !p.untrimmed_touches_ground;
    os << (p.height_over_span ? num(*p.height_over_span) : "") << "," << num(p.alpha_deg) << ","
       << num(p.deflection_deg) << "," << num(p.CL) << "," << num(p.CM) << "," << num(p.CL_potential) << ","
       << num(p.CL_vortex) << "," << (u ? num(p.CL_untrimmed) : "") << "," << (u ? num(p.CM_untrimmed) : "") << ","
       << (u ? num(p.lift_lost) : "") << "," << num(p.CL_alpha_per_deg) << "," << num(p.CM_alpha_per_deg) << ","
       << num(p.CN_alpha_per_deg) << "," << num(p.dCM_dCL) << "," << num(p.neutral_point_x) << "," << num(p.static_margin_mac) << ","
       << num(p.static_margin_root) << "," << num(p.CL_delta_per_deg) << "," << num(p.CM_delta_per_deg) << ","
       << (p.stability_one_sided ? "true" : "false") << "," << p.iterations << "," << p.solves << ","
       << (p.converged ? "true" : "false") << "\n";
  }
  return os.str();
}

std::string write_trim_table(const TrimResult& r) {
  trim_to_json(r);
  std::ostringstream os;
  char buf[256];
  std::snprintf(buf, sizeof buf, "vlmfig trim (%s): CL = %.4f, CM = 0 about x = %.4f (ref. chord %.4f), flap %zu (%s edge)\n",
                std::string(to_string(r.variant)).c_str(), r.target_CL, r.moment_x, r.reference_chord, r.flap,
                edge_name(r.edge));
  os << buf;
  std::snprintf(buf, sizeof buf, "%8s %9s %9s %9s %10s %9s %9s %9s %9s %5s\n", "h/b", "alpha", "delta", "CL", "CM",
                "CL_p", "CL_v", "CL(d=0)", "lift_lost", "iter");
  os << buf;
  for (const TrimPoint& p : r.points) {
    const std::string hb = p.height_over_span ? fmt("%.4f", *p.height_over_span) : "free";
    const std::string u = p.untrimmed_touches_ground ? "ground" : fmt("%9.4f", p.CL_untrimmed);
    const std::string l = p.untrimmed_touches_ground ? "-" : fmt("%9.4f", p.lift_lost);
    // CM is printed to 1e-7 so that a residual below the 1e-6 tolerance shows as 0.
    std::snprintf(buf, sizeof buf, "%8s %9.4f %9.4f %9.4f %10.7f %9.4f %9.4f %9s %9s %5d\n", hb.c_str(), p.alpha_deg,
                  p.deflection_deg, p.CL, p.CM + 0.0, p.CL_potential, p.CL_vortex, u.c_str(), l.c_str(), p.iterations);
    os << buf;
  }
  std::snprintf(buf, sizeof buf,
                "stability at the trim point (per deg; x_np = moment_x - CM_a/CN_a * ref. chord; static margin "
                "(x_np - moment_x) on the MAC %.4f and the root chord %.4f, positive stable):\n",
                r.mean_aerodynamic_chord, r.root_chord);
  os << buf;
  std::snprintf(buf, sizeof buf, "%8s %9s %10s %9s %9s %9s %9s %10s %10s\n", "h/b", "CL_a", "CM_a", "dCM/dCL", "x_np",
                "SM_mac", "SM_c0", "CL_delta", "CM_delta");
  os << buf;
  for (const TrimPoint& p : r.points) {
    const std::string hb = p.height_over_span ? fmt("%.4f", *p.height_over_span) : "free";
    std::snprintf(buf, sizeof buf, "%8s %9.5f %10.6f %9.4f %9.4f %9.4f %9.4f %10.6f %10.6f%s\n", hb.c_str(),
                  p.CL_alpha_per_deg, p.CM_alpha_per_deg, p.dCM_dCL, p.neutral_point_x, p.static_margin_mac,
                  p.static_margin_root, p.CL_delta_per_deg, p.CM_delta_per_deg,
                  p.stability_one_sided ? " (one-sided)" : "");
    os << buf;
  }
  return os.str();
}

}  // namespace vlmfig
