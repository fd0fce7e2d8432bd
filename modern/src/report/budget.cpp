// report/budget.cpp - see budget.hpp.
#include "vlmfig/report/budget.hpp"
#include "vlmfig/report/validation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <regex>

namespace vlmfig::report {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

std::string lattice_text(const std::vector<LatticeSize>& l) {
  std::string s;
  for (const auto& x : l) s += (s.empty() ? "" : ", ") + std::to_string(x.chordwise) + "x" + std::to_string(x.spanwise);
  return s;
}

bool parse_lat(const std::string& text, int& nc, int& ns, Spacing& sp) {
  std::smatch m;
  static const std::regex re("([0-9]+)\\s*x\\s*([0-9]+)");
  if (!std::regex_search(text, m, re)) return false;
  nc = std::stoi(m[1]);
  ns = std::stoi(m[2]);
  sp = text.find("cosine") != std::string::npos ? Spacing::cosine : Spacing::uniform;
  return true;
}

const QuantityConvergence* find_q(const PointConvergence& p, const std::string& name) {
  for (const auto& q : p.quantities)
    if (q.name == name) return &q;
  return nullptr;
}

// Discretisation error of the value on the run's lattice (index `at` of the
// study): Fs |f - f_ext| / |f| with the Richardson limit of the study, Fs
// 1.25; without a limit (oscillating or diverging sequence), Roache's
// two-grid estimate of the two finest lattices with Fs = 3 as a bound.
std::optional<double> error_at(const QuantityConvergence& q, std::size_t at) {
  if (at >= q.values.size() || !q.values[at] || *q.values[at] == 0.0) return std::nullopt;
  const double f = *q.values[at];
  if (q.limit) return kSafetyFactorThree * std::fabs(f - *q.limit) / std::fabs(f);
  const std::size_t n = q.values.size();
  if (n >= 2 && q.values[n - 1] && q.values[n - 2])
    return kSafetyFactorTwo * std::fabs(*q.values[n - 1] - *q.values[n - 2]) / std::fabs(f);
  return std::nullopt;
}

}  // namespace

std::vector<LatticeSize> refinement_of(int nc, int ns) {
  // Geometrically similar lattices (same chordwise : spanwise ratio), so that
  // one cell size h describes each: factors 1, 2, 3, 4 of the run's lattice;
  // when the finest would exceed 2000 panels (report generation time),
  // factors 1, 1.5, 2, 2.5, or 0.5, 0.75, 1, 1.25 around a large lattice.
  const double p = static_cast<double>(nc) * ns;
  const std::vector<double> f = p * 16.0 <= 2000.0   ? std::vector<double>{1.0, 2.0, 3.0, 4.0}
                                : p * 6.25 <= 2000.0 ? std::vector<double>{1.0, 1.5, 2.0, 2.5}
                                                     : std::vector<double>{0.5, 0.75, 1.0, 1.25};
  std::vector<LatticeSize> out;
  for (double x : f) {
    LatticeSize l{std::max(1, static_cast<int>(std::lround(nc * x))), std::max(1, static_cast<int>(std::lround(ns * x)))};
    if (out.empty() || l.panels() > out.back().panels()) out.push_back(l);
  }
  return out;
}

std::string development_text(const DataSet& ds) {
  if (ds.development_status == "held_out") return "held out";
  if (ds.development_status != "used") return "not recorded";
  std::string s = "used in development: ";
  for (std::size_t i = 0; i < ds.development_informed.size(); ++i)
    s += (i ? "; " : "") + ds.development_informed[i];
  return s;
}

Budget budget_of(const DataSetComparison& c, const EngineRun& run, Runner& runner) {
  (void)runner;
  Budget b;
  const DataSet& ds = *c.ds;
  for (const auto& [k, v] : ds.uncertainty)
    b.data_uncertainty += (b.data_uncertainty.empty() ? "" : ", ") + k + " " + fmt("%g", v);
  if (b.data_uncertainty.empty()) b.data_uncertainty = "none stated";
  if (!ds.uncertainty_source.empty()) b.data_uncertainty += " (" + ds.uncertainty_source + ")";
  DiscretisationEstimate& d = b.discretisation;
  // The representative point and quantity of the comparison.
  const ComparedPoint* first = nullptr;
  std::vector<double> xs;
  for (const auto& p : run.points)
    if (!p.separate && p.ok) {
      if (!first) first = &p;
      xs.push_back(p.x);
    }
  if (!first) {
    d.note = "no compared point";
    b.lattice = run.setup;
    return b;
  }
  Spec s;
  int nc = 5, ns = 4;
  Spacing sp = Spacing::uniform;
  if (!parse_lat(run.setup, nc, ns, sp)) parse_lat(first->group, nc, ns, sp);
  if (!parse_lat(run.setup, nc, ns, sp) && !parse_lat(first->group, nc, ns, sp)) {
    nc = 20;  // AVL rows: 20 x 20 cosine unless the lattice column says otherwise
    ns = 20;
    sp = Spacing::cosine;
  }
  s.chordwise = nc;
  s.spanwise = ns;
  s.spacing = sp;
  b.lattice = std::to_string(nc) + " x " + std::to_string(ns) + (sp == Spacing::cosine ? " cosine" : " uniform");
  std::string quantity = "CL";
  if (ds.kind == "experiment") {
    std::sort(xs.begin(), xs.end());
    const double A = std::stod(first->label.substr(2, first->label.find(' ') - 2));
    s.le_sweep_deg = delta_sweep_deg(A);
    s.alpha_deg = {xs[xs.size() / 2]};
    s.wake = run.setup.find("flat") != std::string::npos ? WakeModel::flat : WakeModel::relaxed;
    d.where = "A = " + fmt("%g", A) + ", alpha " + fmt("%g", s.alpha_deg[0]) + " deg (median compared alpha)";
  } else if (ds.kind == "closed_form" || c.x_name == "A") {
    const double A = first->x;
    s.le_sweep_deg = delta_sweep_deg(A);
    s.wake = WakeModel::flat;
    s.alpha_deg = {10.0};
    quantity = "Kv";
    d.where = "A = " + fmt("%g", A) + ", alpha 10 deg, flat wake";
  } else {
    s.le_sweep_deg = 70.0;
    s.wake = WakeModel::flat;
    s.alpha_deg = {10.0};
    quantity = "CL_p";
    d.where = "70 deg delta, alpha 10 deg, flat wake, free air";
  }
  d.quantity = quantity;
  const Engine e = run.engine == Engine::port ? Engine::legacy : run.engine;
  if (e == Engine::reference && !reference_available()) {
    d.note = "reference variant not available";
    return b;
  }
  const auto lats = refinement_of(nc, ns);
  d.lattices = lattice_text(lats);
  static std::map<std::string, ConvergenceStudy> cache;
  const std::string key = engine_name(e) + "|" + s.key();
  try {
    auto it = cache.find(key);
    if (it == cache.end()) it = cache.emplace(key, converge(s.to_case(e), lats)).first;
    const ConvergenceStudy& st = it->second;
    const QuantityConvergence* q = find_q(st.points.at(0), quantity);
    if (!q) throw std::runtime_error("quantity " + quantity + " missing");
    d.q = *q;
    d.computed = true;
    std::size_t at = 0;
    for (std::size_t i = 0; i < st.lattices.size(); ++i)
      if (st.lattices[i].chordwise == nc && st.lattices[i].spanwise == ns) at = i;
    const auto err = error_at(*q, at);
    d.note = (err ? fmt("%.2g", 100.0 * *err) + " % on " + std::to_string(nc) + "x" + std::to_string(ns) : "-") +
             " (" + to_string(q->status) + (q->order ? ", p " + fmt("%.2f", *q->order) : "") + ")";
    const WakeConvergence& w = st.points.at(0).wake.at(at);
    b.wake = w.model == WakeModel::flat ? "flat (no residual)"
                                        : std::string(w.converged ? "converged" : "NOT converged") + ", " +
                                              fmt("%.2g", w.residual_deg) + " deg after " +
                                              std::to_string(w.iterations) + " solves";
  } catch (const std::exception& ex) {
    d.note = std::string("study failed: ") + ex.what();
  }
  if (run.engine == Engine::port) d.note += " (legacy variant's study: the port equals it to 1e-9)";
  return b;
}

// ------------------------------------------------------------ derivatives
namespace {

Case avl_delta(int n, double alpha_deg, std::optional<double> h, bool flap, std::vector<double> deflection = {0.0}) {
  Case c;  // reference variant
  c.title = "AVL derivative comparison";
  c.planform.leading_edge_sweep_deg = {70.0};
  c.lattice.chordwise = n;
  c.lattice.spanwise = n;
  c.lattice.spacing = Spacing::cosine;
  c.wake.model = WakeModel::flat;
  c.flight.alpha_deg = {alpha_deg};
  if (h) c.flight.height_over_span = {*h};
  c.reference.chord = 1.0;
  c.reference.moment_x = 0.0;
  if (flap) {
    // AVL's flap: full span, hinge at 88 % of the local chord (x = 0.88 +
    // 0.12 y tan 70 on this delta), ended at 95 % of the semi-span (the
    // hinge point must lie inside the planform; the last 5 % of the span
    // carries 0.25 % of the area).
    const double s = std::tan(20.0 * kDeg);
    Flap f;
    f.edge = FlapEdge::trailing;
    f.hinge = {{{0.88, 0.0}, {0.88 + 0.12 * 0.95, 0.95 * s}}};
    f.deflection_deg = std::move(deflection);
    c.flaps.push_back(f);
  }
  return c;
}

struct Quantity {
  std::string name;
  // value per deg on lattice n (reference variant)
  std::function<double(int)> eval;
};

}  // namespace

std::vector<DerivativeCheck> avl_derivative_checks(const DataSet& avl) {
  std::vector<DerivativeCheck> out;
  auto row_value = [&](const std::string& q, const std::string& model, const std::string& ground, double alpha,
                       const std::string& hb) -> std::optional<double> {
    for (const auto& r : avl.rows)
      if (cell(r, "quantity") == q && cell(r, "model") == model && cell(r, "ground") == ground &&
          number(r, "alpha_deg") && std::fabs(*number(r, "alpha_deg") - alpha) < 1e-9 && cell(r, "h_over_b") == hb &&
          cell(r, "lattice") == "20x20 cosine")
        return number(r, "value");
    return std::nullopt;
  };
  std::optional<double> cla20, cla5;
  for (const auto& r : avl.rows)
    if (cell(r, "quantity") == "CL_alpha_per_rad") (cell(r, "lattice") == "20x20 cosine" ? cla20 : cla5) = number(r, "value");
  if (!cla20 || !cla5) return out;
  // AVL's own discretisation error on 20 x 20: two-lattice GCI of its slope
  // (5 x 4 uniform vs 20 x 20 cosine), Fs 3, assumed first order, r =
  // sqrt(400/20). The spacing differs between the two, so this is an
  // estimate of size, stated as such.
  const double r_avl = std::sqrt(400.0 / 20.0);
  const double avl_rel = kSafetyFactorTwo * std::fabs(*cla5 - *cla20) / *cla20 / (r_avl - 1.0);
  const double print = avl.uncertainty.count("value_abs") ? avl.uncertainty.at("value_abs") : 0.0;
  const std::vector<int> lats = {10, 14, 20, 28};
  const std::size_t at20 = 2;
  auto study = [&](DerivativeCheck& d, const std::function<double(int)>& f, double extra_rel, const std::string& extra_text,
                   double print_abs, double model_form_abs = 0.0, const std::string& model_form_text = "") {
    try {
      std::vector<double> v, h;
      for (int n : lats) {
        v.push_back(f(n));
        h.push_back(1.0 / n);
      }
      const QuantityConvergence q = estimate(d.quantity, v, h);
      d.model = v[at20];
      const auto err = error_at(q, at20);
      const double ours = err ? *err * std::fabs(d.model) : std::fabs(v[3] - v[2]) * kSafetyFactorTwo;
      d.tol = print_abs + avl_rel * std::fabs(d.avl) + ours + extra_rel * std::fabs(d.avl) + model_form_abs;
      d.tol_text = "AVL printing " + fmt("%.2g", print_abs) + " + AVL 20x20 discretisation " +
                   fmt("%.2g", 100 * avl_rel) + " % (" + fmt("%.2g", avl_rel * std::fabs(d.avl)) + ") + ours on 20x20 " +
                   fmt("%.2g", ours) + " (" + to_string(q.status) + ", lattices 10..28 cosine)" +
                   (extra_text.empty() ? std::string() : " + " + extra_text) +
                   (model_form_text.empty() ? std::string() : " + " + model_form_text);
      d.computed = true;
      d.pass = std::fabs(d.model - d.avl) <= d.tol;
    } catch (const std::exception& e) {
      d.note = e.what();
    }
    out.push_back(d);
  };
  {
    DerivativeCheck d;
    d.quantity = "dCL/dalpha";
    d.condition = "alpha 0, free air";
    d.avl = *cla20 * kDeg;
    d.avl_origin = "CL_alpha 20x20 cosine (" + fmt("%.4f", *cla20) + " per rad)";
    study(
        d,
        [&](int n) {
          Case c = avl_delta(n, 0.0, std::nullopt, false);
          c.derivatives.alpha = true;
          return *analyze(c).points.at(0).derivatives->dCL_dalpha_per_deg;
        },
        0.0, "", print * kDeg);
  }
  {
    // AVL prints no Cm_alpha: CM/alpha = c0 + c2 alpha^2 through its rows at
    // 5 and 10 deg gives c0; the same through 10 and 15 deg measures the
    // extrapolation's own error (its difference is added to the tolerance).
    const auto c5 = row_value("CM_apex", "P", "OGE", 5, ""), c10 = row_value("CM_apex", "P", "OGE", 10, ""),
               c15 = row_value("CM_apex", "P", "OGE", 15, "");
    if (c5 && c10 && c15) {
      auto c0 = [](double a1, double m1, double a2, double m2) {
        const double y1 = m1 / (a1 * kDeg), y2 = m2 / (a2 * kDeg);
        const double x1 = std::pow(a1 * kDeg, 2), x2 = std::pow(a2 * kDeg, 2);
        return y1 - (y2 - y1) / (x2 - x1) * x1;
      };
      const double e1 = c0(5, *c5, 10, *c10), e2 = c0(10, *c10, 15, *c15);
      DerivativeCheck d;
      d.quantity = "dCM/dalpha (apex)";
      d.condition = "alpha 0, free air";
      d.avl = e1 * kDeg;
      d.avl_origin = "extrapolated from CM(apex) at alpha 5 and 10 deg, model P (" + fmt("%.4f", e1) + " per rad)";
      study(
          d,
          [&](int n) {
            Case c = avl_delta(n, 0.0, std::nullopt, false);
            c.derivatives.alpha = true;
            return *analyze(c).points.at(0).derivatives->dCM_dalpha_per_deg;
          },
          std::fabs(e1 - e2) / std::fabs(e1), "extrapolation " + fmt("%.2g", std::fabs(e1 - e2) * kDeg) + " (5/10 vs 10/15 deg fit)",
          print / (5.0 * kDeg) * kDeg);
    }
  }
  // Flap: AVL's increment for +8.5 deg (normals rotated: linear in sin delta)
  // per degree; ours the central difference (+-0.5 deg) of the attached-flow
  // lift CN cos a + CT sin a (avl_lift: AVL's CL definition, no vortex lift)
  // and of CM_p (AVL's apex Cm). AVL's linearisation: its increment is
  // sin(8.5 deg)/8.5 deg of the linear one (0.37 % below), added.
  const double lin = 1.0 - std::sin(8.5 * kDeg) / (8.5 * kDeg);
  struct F {
    std::string q, model, ground, hb;
    double alpha;
    std::optional<double> h;
  };
  for (const F& f : {F{"dCL_flap", "P", "OGE", "", 8, std::nullopt}, F{"dCM_apex_flap", "P", "OGE", "", 8, std::nullopt},
                     F{"dCL_flap", "P", "OGE", "", 24, std::nullopt}, F{"dCM_apex_flap", "P", "OGE", "", 24, std::nullopt},
                     F{"dCL_flap", "T", "GE", "0.1", 8, 0.1}, F{"dCM_apex_flap", "T", "GE", "0.1", 8, 0.1},
                     F{"dCL_flap", "T", "GE", "0.1", 24, 0.1}, F{"dCM_apex_flap", "T", "GE", "0.1", 24, 0.1}}) {
    const auto v = row_value(f.q, f.model, f.ground, f.alpha, f.hb);
    if (!v) continue;
    DerivativeCheck d;
    const bool cl = f.q == "dCL_flap";
    d.quantity = cl ? "dCL_p/ddelta" : "dCM_p/ddelta (apex)";
    d.condition = "alpha " + fmt("%g", f.alpha) + ", " + (f.h ? "h/b " + f.hb + " (AVL model T)" : "free air (AVL model P)");
    d.avl = *v / 8.5;
    d.avl_origin = f.q + " for +8.5 deg / 8.5 (" + fmt("%.4f", *v) + ")";
    // Model-form term of the wake (issue 13): AVL's model P (free-air rows)
    // sheds its legs along the body x axis, i.e. a flat wake in the chord
    // plane; model T (ground rows) along the free stream, as the reference's
    // flat wake (`flat_wake_along_freestream`). The term is our own value
    // with AVL's wake direction minus our value, computed on 20 x 20: for
    // the P rows the reference run with flat_wake_along_freestream = false;
    // for the T rows the two directions are the same (term 0; AVL T's legs
    // leave each bound vortex, ours the trailing edge: no switch of this
    // solver, not computed here).
    auto value = [&](int n, bool avl_wake) {
      Case c = avl_delta(n, f.alpha, f.h, true, {-0.5, 0.5});
      if (avl_wake && f.model == "P") c.model.flat_wake_along_freestream = false;
      const Result r = analyze(c);
      const Loads& lo = r.points.at(0).loads;
      const Loads& hi = r.points.at(1).loads;
      return cl ? avl_lift(hi, f.alpha) - avl_lift(lo, f.alpha) : hi.CM_potential - lo.CM_potential;
    };
    double wake_term = 0.0;
    std::string wake_text;
    if (f.model == "P") {
      try {
        const double avl_wake = value(20, true);
        wake_term = std::fabs(avl_wake - value(20, false));
        d.model_avl_wake = avl_wake;
        wake_text = "wake model " + fmt("%.2g", wake_term) + " (ours with AVL P's chord-plane wake " +
                    fmt("%.5f", avl_wake) + ")";
      } catch (const std::exception& e) {
        wake_text = std::string("wake model not computed: ") + e.what();
      }
    } else {
      wake_text = "wake model 0 (AVL T's wake and ours both along the free stream)";
    }
    study(
        d, [&](int n) { return value(n, false); }, lin, "AVL's linearisation " + fmt("%.2g", 100 * lin) + " %",
        print / 8.5, wake_term, wake_text);
  }
  return out;
}

}  // namespace vlmfig::report
