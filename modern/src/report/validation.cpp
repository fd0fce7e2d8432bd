// report/validation.cpp - engines vs data sets (see validation.hpp).
#include "vlmfig/report/validation.hpp"

#include "vlmfig/converge.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <regex>
#include <set>

namespace vlmfig::report {

double avl_lift(const Loads& l, double alpha_deg) {
  const double a = alpha_deg * std::numbers::pi / 180.0;
  if (l.CT_potential == 0.0 && l.CN_potential == 0.0) return l.CL_potential / (std::cos(a) * std::cos(a));
  return l.CN_potential * std::cos(a) + l.CT_potential * std::sin(a);
}

std::vector<LatticeSize> row_lattice_triple(int nc, int ns) {
  const bool finer = nc * ns < kRowTripleFinerBelow;
  const std::vector<double> f = finer ? std::vector<double>{1.0, 2.0, 3.0} : std::vector<double>{0.5, 0.75, 1.0};
  std::vector<LatticeSize> out;
  for (double x : f) {
    const LatticeSize l{std::max(1, static_cast<int>(std::lround(nc * x))),
                        std::max(1, static_cast<int>(std::lround(ns * x)))};
    if (out.empty() || l.panels() > out.back().panels()) out.push_back(l);
  }
  return out;
}

RowDiscretisation row_discretisation(const std::vector<LatticeSize>& lattices,
                                     const std::vector<std::optional<double>>& values, int run_nc, int run_ns) {
  RowDiscretisation d;
  d.lattices = lattices;
  const std::size_t n = lattices.size();
  if (n < 2 || values.size() != n) return d;
  d.run_is_finest = lattices.back().chordwise == run_nc && lattices.back().spanwise == run_ns;
  std::vector<double> h;
  for (std::size_t i = 0; i < n; ++i) {
    if (!values[i] || !std::isfinite(*values[i])) return d;
    d.values.push_back(*values[i]);
    h.push_back(1.0 / std::sqrt(static_cast<double>(lattices[i].panels())));
  }
  d.q = estimate("row", d.values, h);
  const std::size_t at = d.run_is_finest ? n - 1 : 0;
  const double f = d.values[at];
  char b[160];
  if (d.q.status == ConvergenceStatus::round_off) {
    d.error_abs = 0.0;
    d.scheme = "converged to round-off";
  } else if (d.q.limit && d.q.order && !d.q.order_assumed && *d.q.order >= kRowOrderMin &&
             *d.q.order <= kRowOrderMax) {
    if (d.run_is_finest && d.q.gci_abs) {
      d.error_abs = *d.q.gci_abs;
      std::snprintf(b, sizeof b, "GCI_fine, Fs 1.25, p %.2f", *d.q.order);
    } else {
      d.error_abs = kSafetyFactorThree * std::fabs(f - *d.q.limit);
      std::snprintf(b, sizeof b, "1.25 |f - f_ext|, p %.2f", *d.q.order);
    }
    d.scheme = b;
  } else {
    // No Richardson limit, or an observed order outside [kRowOrderMin,
    // kRowOrderMax]: Roache's two-lattice estimate of the run lattice and
    // its neighbour in the triple, Fs 3, first order assumed.
    const std::size_t nb = d.run_is_finest ? n - 2 : 1;
    const double r = d.run_is_finest ? h[nb] / h[at] : h[at] / h[nb];
    d.error_abs = kSafetyFactorTwo * std::fabs(d.values[nb] - f) / (std::pow(r, kAssumedOrder) - 1.0);
    if (d.q.order && d.q.limit && !d.q.order_assumed)
      std::snprintf(b, sizeof b, "observed p %.2f outside %.1f..%.1f", *d.q.order, kRowOrderMin, kRowOrderMax);
    else
      std::snprintf(b, sizeof b, "%s", to_string(d.q.status).c_str());
    d.scheme = "two-lattice, Fs 3, p 1 assumed (" + std::string(b) + ")";
  }
  return d;
}

namespace {

// Closes one engine's run over a data set: unavailable when no row could be
// compared, otherwise a note naming the rows that were not run.
void finish_run(EngineRun& run, const std::string& why, DataSetComparison& out) {
  if (run.points.empty()) {
    run.available = false;
    run.note = why.empty() ? "no comparable rows" : why;
  } else if (!why.empty()) {
    run.note = "some rows not run: " + why;
  }
  out.runs.push_back(run);
}

constexpr double kDeg = std::numbers::pi / 180.0;
const std::vector<Engine> kEngines = {Engine::port, Engine::legacy, Engine::reference};

// A run's set-up without its wake-node label: the variants run the same
// lattice with their own default node spacing, and a miss is compared with
// the other variant on the same lattice.
std::string lattice_setup(const std::string& setup) {
  static const std::regex wake_label(R"(\d+ wake nodes x [0-9.]+ c0)");
  return std::regex_replace(setup, wake_label, "wake");
}

// The wake a run's rows use: each engine's own default node spacing (the
// listing's 0.2 c0 for the port and legacy, 0.1 c0 for the reference).
std::string wake_setup(Engine e) {
  Case c;
  c.model = model_preset(e == Engine::reference ? Variant::reference : Variant::legacy);
  char b[64];
  std::snprintf(b, sizeof b, "%d wake nodes x %.1f c0", c.wake.nodes, wake_node_spacing(c));
  return b;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// Which engines can run a Spec; empty string = can run.
std::string cannot_run(Engine e, const Spec& s, const Runner& r) {
  if (e == Engine::reference && !reference_available())
    return "not available: " + reference_unavailable_reason();
  if (e == Engine::port) {
    if (!r.available(Engine::port)) return "not available: " + r.legacy_exe().string() + " not found";
    if (s.chordwise > 10 || s.spanwise > 9 || s.spacing != Spacing::uniform || s.wake_nodes.value_or(10) > 19)
      return "outside the port's limits (BLOK.FOR arrays: 10 x 9 panels, 19 wake nodes; uniform spacing only)";
  }
  return {};
}

struct Lat {
  int nc = 5, ns = 4;
  Spacing sp = Spacing::uniform;
};
Lat parse_lattice(const std::string& text) {
  Lat l;
  std::smatch m;
  static const std::regex re("([0-9]+)\\s*x\\s*([0-9]+)");
  if (std::regex_search(text, m, re)) {
    l.nc = std::stoi(m[1]);
    l.ns = std::stoi(m[2]);
  }
  if (text.find("cosine") != std::string::npos) l.sp = Spacing::cosine;
  return l;
}

std::string wake_text(const WakeConvergence& w) {
  if (w.model == WakeModel::flat) return "flat";
  return std::string(w.converged ? "conv. " : "NOT conv. ") + fmt("%.2g", w.residual_deg) + " deg, " +
         std::to_string(w.iterations) + " solves";
}

// The row's values on its lattice triple: f(nc, ns) -> value or nullopt.
template <class F>
RowDiscretisation row_study(int nc, int ns, F&& f) {
  const auto tri = row_lattice_triple(nc, ns);
  std::vector<std::optional<double>> vals;
  for (const auto& l : tri) vals.push_back(f(l.chordwise, l.spanwise));
  return row_discretisation(tri, vals, nc, ns);
}

std::string column_with_quantity(const DataSet& ds, const std::string& q) {
  for (const auto& c : ds.columns) {
    auto it = ds.column_meta.find(c);
    if (it != ds.column_meta.end() && cell(it->second, "quantity") == q) return c;
  }
  return {};
}

double unc(const DataSet& ds, const std::string& q, double value) {
  double t = 0.0;
  if (auto it = ds.uncertainty.find(q + "_abs"); it != ds.uncertainty.end()) t += it->second;
  if (auto it = ds.uncertainty.find(q + "_rel"); it != ds.uncertainty.end()) t += it->second * std::fabs(value);
  return t;
}

std::string rule_text(const DataSet& ds, const RowClass& rc) {
  if (rc.status != RowStatus::separate) return {};
  return "report_separately #" + std::to_string(rc.rule + 1) + " (" + describe(ds.report_separately[rc.rule].when) + ")";
}

void count_rules(const DataSet& ds, const std::vector<RowClass>& cls, DataSetComparison& out) {
  out.rows = static_cast<int>(ds.rows.size());
  out.excluded_by_rule.assign(ds.exclude.size(), 0);
  out.separate_by_rule.assign(ds.report_separately.size(), 0);
  for (const auto& rc : cls) {
    if (rc.status == RowStatus::excluded) {
      ++out.excluded;
      ++out.excluded_by_rule[rc.rule];
    } else if (rc.status == RowStatus::separate) {
      ++out.separate;
      ++out.separate_by_rule[rc.rule];
    }
  }
}

// ---------------------------------------------------------------- experiment
bool is_cl_alpha_experiment(const DataSet& ds) {
  return ds.kind == "experiment" && ds.geometry.count("planform") && ds.geometry.at("planform") == "pointed_delta" &&
         !column_with_quantity(ds, "alpha_deg").empty() && !column_with_quantity(ds, "CL").empty() &&
         !column_with_quantity(ds, "aspect_ratio").empty();
}

// Method baseline of a CL(alpha) experiment on pointed deltas: a peer data
// set (pointed deltas, columns Kp and Kv, an aspect-ratio column) gives Kp,
// Kv per A (its first row of each A); CL = Kp sin a cos^2 a + Kv cos a sin^2 a
// is the suction analogy with that program's constants (Polhamus's formula).
struct Baseline {
  std::string name;
  std::map<double, std::pair<double, double>> kp_kv;
};
Baseline find_baseline(const std::vector<DataSet>& all) {
  Baseline b;
  for (const auto& d : all) {
    if (d.kind != "peer_program" || d.layout != "wide" || !d.geometry.count("planform") ||
        d.geometry.at("planform") != "pointed_delta")
      continue;
    const std::string car = column_with_quantity(d, "aspect_ratio"), ckp = column_with_quantity(d, "Kp"),
                      ckv = column_with_quantity(d, "Kv");
    if (car.empty() || ckp.empty() || ckv.empty()) continue;
    std::string lattices;
    for (const auto& r : d.rows) {
      const auto A = number(r, car), kp = number(r, ckp), kv = number(r, ckv);
      if (!A || !kp || !kv || b.kp_kv.count(*A)) continue;
      b.kp_kv[*A] = {*kp, *kv};
      const std::string lat = cell(r, "lattice");
      if (!lat.empty() && lattices.find(lat) == std::string::npos) lattices += (lattices.empty() ? "" : ", ") + lat;
    }
    if (!b.kp_kv.empty()) {
      b.name = "suction-analogy formula CL = Kp sin a cos^2 a + Kv cos a sin^2 a with Kp, Kv of `" + d.id + "`" +
               (lattices.empty() ? std::string() : " (" + lattices + ")");
      return b;
    }
  }
  return b;
}

void compare_experiment(const DataSet& ds, const std::vector<RowClass>& cls, Runner& runner, DataSetComparison& out,
                        const std::vector<DataSet>& all) {
  const std::string ca = column_with_quantity(ds, "alpha_deg"), ccl = column_with_quantity(ds, "CL"),
                    car = column_with_quantity(ds, "aspect_ratio");
  const Baseline base = find_baseline(all);
  out.baseline_name = base.name;
  out.verdict_rule = base.name.empty()
                         ? "all compared points within the per-point tolerance"
                         : "per aspect ratio, RMS over the compared points <= the method baseline's RMS over the same "
                           "points + the engine's own discretisation error (RMS over the same points of Roache's "
                           "two-lattice GCI of CL, 3 |CL(2n) - CL(n)| with the lattice refined 2 x; first order "
                           "assumed; the baseline is the " + base.name +
                               "): an engine passes when it is as close to the data as the suction analogy itself";
  const double cl_abs = unc(ds, "CL", 0.0), a_abs = unc(ds, "alpha_deg", 0.0);
  out.method = "CL(alpha) of each row at its own alpha, pointed delta of the row's aspect ratio (tan sweep = 4/A), "
               "free air, relaxed wake (VLM-FIG's normal mode), moments about the apex";
  out.tolerance = "tol = CL_abs (" + fmt("%.3g", cl_abs) + ") + |dCL/dalpha|_data x alpha_abs (" + fmt("%.3g", a_abs) +
                  " deg; slope from neighbouring points of the same series) + " + fmt("%.0f", kExperimentAllowance * 100) +
                  " % of CL (model allowance: " + kExperimentAllowanceReason + ")";
  // Local data slope per row, within its first series (or its aspect ratio).
  std::map<std::string, std::vector<std::size_t>> groups;
  auto group_of = [&](std::size_t r) {
    if (!cls[r].series.empty()) return ds.series[cls[r].series.front()].id;
    return "A=" + cell(ds.rows[r], car);
  };
  std::map<double, std::set<double>> alphas;  // A -> alphas
  for (std::size_t r = 0; r < ds.rows.size(); ++r) {
    if (cls[r].status == RowStatus::excluded) continue;
    const auto a = number(ds.rows[r], ca), A = number(ds.rows[r], car);
    if (!a || !A || *a == 0.0) continue;
    groups[group_of(r)].push_back(r);
    alphas[*A].insert(*a);
  }
  std::map<std::size_t, double> slope;
  for (auto& [g, idx] : groups) {
    std::sort(idx.begin(), idx.end(), [&](std::size_t p, std::size_t q) {
      return *number(ds.rows[p], ca) < *number(ds.rows[q], ca);
    });
    for (std::size_t k = 0; k < idx.size(); ++k) {
      const std::size_t lo = k == 0 ? k : k - 1, hi = k + 1 < idx.size() ? k + 1 : k;
      const double da = *number(ds.rows[idx[hi]], ca) - *number(ds.rows[idx[lo]], ca);
      slope[idx[k]] = da > 0 ? (*number(ds.rows[idx[hi]], ccl) - *number(ds.rows[idx[lo]], ccl)) / da : 0.05;
    }
  }
  struct Setup {
    int nc, ns;
    std::string text;
    bool port;
  };
  const std::vector<Setup> setups = {
      {5, 4, "5 x 4 (as listed in PANEL.FOR)", true},
      {10, 9, "10 x 9 (the port's largest lattice)", false}};
  for (const auto& su : setups) {
    for (Engine e : kEngines) {
      EngineRun run;
      run.engine = e;
      run.setup = su.text + ", " + wake_setup(e) + ", relaxed";
      if (e == Engine::port && !su.port) {
        run.available = false;
        run.note = "not run on this lattice (slow; the port equals the legacy variant to 1e-9, see the cross-check)";
        out.runs.push_back(run);
        continue;
      }
      std::map<double, Spec> specs;
      for (const auto& [A, as] : alphas) {
        Spec s;
        s.le_sweep_deg = delta_sweep_deg(A);
        s.chordwise = su.nc;
        s.spanwise = su.ns;
        s.alpha_deg.assign(as.begin(), as.end());
        specs[A] = s;
      }
      if (!specs.empty()) run.note = cannot_run(e, specs.begin()->second, runner);
      run.available = run.note.empty();
      if (run.available) {
        for (std::size_t r = 0; r < ds.rows.size(); ++r) {
          if (cls[r].status == RowStatus::excluded) continue;
          const auto a = number(ds.rows[r], ca), A = number(ds.rows[r], car), cl = number(ds.rows[r], ccl);
          if (!a || !A || !cl || *a == 0.0) continue;
          const Spec& s = specs[*A];
          const auto& res = runner.get(e, s);
          const auto pos = std::lower_bound(s.alpha_deg.begin(), s.alpha_deg.end(), *a) - s.alpha_deg.begin();
          ComparedPoint p;
          {
            // The row's own discretisation error: its CL on the triple.
            const Engine te = e == Engine::port ? Engine::legacy : e;
            const auto tri = row_lattice_triple(su.nc, su.ns);
            std::vector<std::optional<double>> vals;
            for (const auto& l : tri) {
              Spec t = s;
              t.chordwise = l.chordwise;
              t.spanwise = l.spanwise;
              const auto& tr = runner.get(te, t);
              vals.push_back(tr[pos].ok ? std::optional<double>(tr[pos].loads.CL) : std::nullopt);
            }
            p.disc = row_discretisation(tri, vals, su.nc, su.ns);
          }
          p.wake = wake_text(res[pos].wake);
          p.group = group_of(r);
          p.label = "A=" + cell(ds.rows[r], car) + " alpha=" + fmt("%.2f", *a);
          p.x = *a;
          p.data = *cl;
          p.ok = res[pos].ok;
          p.model = res[pos].loads.CL;
          p.data_unc = cl_abs + std::fabs(slope[r]) * a_abs;
          p.tol = p.data_unc + kExperimentAllowance * std::fabs(*cl);
          p.separate = cls[r].status == RowStatus::separate;
          p.separate_rule = rule_text(ds, cls[r]);
          {
            // The same set-up on the lattice refined 2 x (the port's
            // numbers are the legacy variant's to 1e-9: its refinement is
            // run by the legacy variant, which has no array limits).
            Spec fine = s;
            fine.chordwise *= 2;
            fine.spanwise *= 2;
            const auto& rf = runner.get(e == Engine::port ? Engine::legacy : e, fine);
            if (res[pos].ok && rf[pos].ok)
              p.gci = kSafetyFactorTwo * std::fabs(rf[pos].loads.CL - res[pos].loads.CL) /
                      (std::pow(2.0, kAssumedOrder) - 1.0);
          }
          if (auto it = base.kp_kv.find(*A); it != base.kp_kv.end()) {
            const double ar = *a * kDeg;
            p.baseline_potential = it->second.first * std::sin(ar) * std::cos(ar) * std::cos(ar);
            p.baseline = it->second.first * std::sin(ar) * std::cos(ar) * std::cos(ar) +
                         it->second.second * std::cos(ar) * std::sin(ar) * std::sin(ar);
          }
          run.points.push_back(p);
        }
      }
      out.runs.push_back(run);
    }
  }
}

// ------------------------------------------------------------ peer, wide (VLM-SA)
bool is_wide_delta_peer(const DataSet& ds) {
  return ds.kind == "peer_program" && ds.layout == "wide" && ds.geometry.count("planform") &&
         ds.geometry.at("planform") == "pointed_delta" && !column_with_quantity(ds, "aspect_ratio").empty();
}

double peer_allowance(const std::string& q) {
  return (q == "Kp" || q == "CL_alpha_per_rad") ? kPeerAllowanceKp : kPeerAllowanceOther;
}

void compare_wide_peer(const DataSet& ds, const std::vector<RowClass>& cls, Runner& runner, DataSetComparison& out) {
  const std::string car = column_with_quantity(ds, "aspect_ratio");
  const std::string csw = column_with_quantity(ds, "leading_edge_sweep_deg");
  const bool flat = ds.conditions.count("wake") && ds.conditions.at("wake").rfind("flat", 0) == 0;
  out.x_name = "A";
  out.method = std::string("each row's wing and lattice (column 'lattice'), free air, ") +
               (flat ? "flat wake (as the peer)" : "relaxed wake") +
               "; Kp and Kv at alpha = 10 deg (flat wake: independent of alpha), CL and CM(apex) at the column's alpha";
  out.tolerance = "tol = the data set's stated uncertainty + " + std::string(kPeerAllowanceReason);
  struct Col {
    std::string name, q;
    double alpha;
  };
  std::vector<Col> cols;
  for (const auto& c : ds.columns) {
    static const std::map<std::string, std::string> none;
    const auto mit = ds.column_meta.find(c);
    const auto& m = mit == ds.column_meta.end() ? none : mit->second;
    const std::string q = cell(m, "quantity");
    if (cell(m, "role") != "dependent") continue;
    if (q != "Kp" && q != "Kv" && q != "CL" && q != "CM_apex") continue;
    const auto a = number(m, "alpha_deg");
    cols.push_back({c, q, a ? *a : 10.0});
  }
  for (Engine e : kEngines) {
    EngineRun run;
    run.engine = e;
    run.setup = "lattice of each row; " + wake_setup(e);
    std::string why;
    for (std::size_t r = 0; r < ds.rows.size(); ++r) {
      if (cls[r].status == RowStatus::excluded) continue;
      const auto A = number(ds.rows[r], car);
      if (!A) continue;
      const Lat l = parse_lattice(cell(ds.rows[r], "lattice"));
      for (const auto& col : cols) {
        const auto d = number(ds.rows[r], col.name);
        if (!d) continue;
        Spec s;
        const auto sw = csw.empty() ? std::nullopt : number(ds.rows[r], csw);
        s.le_sweep_deg = sw ? *sw : delta_sweep_deg(*A);
        s.chordwise = l.nc;
        s.spanwise = l.ns;
        s.spacing = l.sp;
        s.wake = flat ? WakeModel::flat : WakeModel::relaxed;
        s.alpha_deg = {col.alpha};
        std::string no = cannot_run(e, s, runner);
        if (no.empty() && s.chordwise * s.spanwise > 400)
          no = "lattices above 400 panels not run (report generation time; VLM-SA's own 20 x 50 vs 10 x 20 "
               "spread is in its data)";
        if (!no.empty()) {
          why = no;
          continue;
        }
        const auto& res = runner.get(e, s);
        ComparedPoint p;
        p.disc = row_study(l.nc, l.ns, [&](int nc, int ns) -> std::optional<double> {
          Spec t = s;
          t.chordwise = nc;
          t.spanwise = ns;
          const auto& tr = runner.get(e == Engine::port ? Engine::legacy : e, t);
          if (!tr[0].ok) return std::nullopt;
          const Loads& L = tr[0].loads;
          return col.q == "Kp" ? L.Kp : col.q == "Kv" ? L.Kv : col.q == "CL" ? L.CL : L.CM;
        });
        p.wake = wake_text(res[0].wake);
        p.group = col.q + (col.q == "CL" || col.q == "CM_apex" ? " alpha " + fmt("%g", col.alpha) : "") + " (" +
                  cell(ds.rows[r], "lattice") + ")";
        p.label = "A=" + cell(ds.rows[r], car) + " " + col.name;
        p.x = *A;
        p.data = *d;
        p.ok = res[0].ok;
        const Loads& L = res[0].loads;
        p.model = col.q == "Kp" ? L.Kp : col.q == "Kv" ? L.Kv : col.q == "CL" ? L.CL : L.CM;
        p.data_unc = unc(ds, col.q, *d);
        p.tol = p.data_unc + peer_allowance(col.q) * std::fabs(*d);
        p.separate = cls[r].status == RowStatus::separate;
        p.separate_rule = rule_text(ds, cls[r]);
        run.points.push_back(p);
      }
    }
    finish_run(run, why, out);
  }
}

// ------------------------------------------------- peer, rectangular (Lamar)
// Lamar & Gloss TN D-7921 Table III: Kp, Kv_le and Kv_se of flat rectangles
// (issue 23: the side edge, Model::side_edge_vortex_lift). Each row's
// rectangle on a 20 x 20 cosine lattice, flat wake, free air, alpha 10 deg
// (flat wake: the factors do not depend on alpha). Only the modern engines
// take a rectangle (the port has the 1990 delta planform); the legacy
// variant has no side-edge term (Kv_se 0).
void compare_rectangular(const DataSet& ds, const std::vector<RowClass>& cls, Runner& runner,
                         DataSetComparison& out) {
  const std::string car = column_with_quantity(ds, "aspect_ratio");
  out.x_name = "A";
  out.method = "each row's rectangle (trapezoid, tip chord = root chord), 20 x 20 cosine lattice, free air, flat "
               "wake, alpha 10 deg; Kv = the leading-edge factor, Kv_se = Lamar's side-edge factor "
               "(suction.hpp: the tip legs' Kutta-Joukowski side force turned normal to the plate)";
  out.tolerance = "tol = the data set's stated uncertainty + " + std::string(kPeerAllowanceReason);
  for (Engine e : kEngines) {
    EngineRun run;
    run.engine = e;
    run.setup = "20 x 20 cosine, flat wake";
    std::string why;
    if (e == Engine::port) {
      run.note = "not run: the Fortran port has the 1990 delta planform only";
      finish_run(run, run.note, out);
      continue;
    }
    for (std::size_t r = 0; r < ds.rows.size(); ++r) {
      if (cls[r].status == RowStatus::excluded) continue;
      const auto A = number(ds.rows[r], car);
      if (!A) continue;
      for (const std::string col : {"Kp", "Kv_le", "Kv_se"}) {
        const auto d = number(ds.rows[r], col);
        if (!d) continue;
        Spec s;
        s.rectangle_aspect_ratio = *A;
        s.chordwise = 20;
        s.spanwise = 20;
        s.spacing = Spacing::cosine;
        s.wake = WakeModel::flat;
        s.alpha_deg = {10.0};
        auto value = [&](const Loads& L) { return col == "Kp" ? L.Kp : col == "Kv_le" ? L.Kv : L.Kv_se; };
        const auto& res = runner.get(e, s);
        ComparedPoint p;
        p.disc = row_study(s.chordwise, s.spanwise, [&](int nc, int ns) -> std::optional<double> {
          Spec t = s;
          t.chordwise = nc;
          t.spanwise = ns;
          const auto& tr = runner.get(e, t);
          if (!tr[0].ok) return std::nullopt;
          return value(tr[0].loads);
        });
        p.wake = wake_text(res[0].wake);
        p.group = col + " (20x20 cosine)";
        p.label = "A=" + cell(ds.rows[r], car) + " " + col;
        p.x = *A;
        p.data = *d;
        p.ok = res[0].ok;
        p.model = value(res[0].loads);
        const std::string q = col == "Kp" ? "Kp" : col;
        p.data_unc = unc(ds, q, *d);
        p.tol = p.data_unc + peer_allowance(q) * std::fabs(*d);
        p.separate = cls[r].status == RowStatus::separate;
        p.separate_rule = rule_text(ds, cls[r]);
        run.points.push_back(p);
      }
    }
    finish_run(run, why, out);
  }
}

// ------------------------------------------------------------ peer, long (AVL)
bool is_long_peer(const DataSet& ds) {
  return ds.kind == "peer_program" && ds.layout == "long" && !ds.quantity_column.empty() &&
         !ds.value_column.empty() && std::find(ds.columns.begin(), ds.columns.end(), "alpha_deg") != ds.columns.end();
}

void compare_long_peer(const DataSet& ds, const std::vector<RowClass>& cls, Runner& runner, DataSetComparison& out) {
  const double sweep = [&] {
    auto it = ds.geometry.find("leading_edge_sweep_deg");
    if (it != ds.geometry.end()) {
      try {
        return std::stod(it->second);
      } catch (...) {
      }
    }
    return 70.0;
  }();
  out.method = "pointed delta (sweep " + fmt("%g", sweep) +
               " deg), each row's lattice, flat wake in the chord plane (AVL: fixed wake, no vortex lift), "
               "AVL's trailing-edge flap for the flap rows (full span, hinge at 88 % of the local chord). Potential-flow "
               "quantities only, converted to AVL's definitions: CL_AVL = CN cos a + CT sin a (the attached-flow "
               "lift of the bound-vortex forces; the port: CLp / cos^2 a), Cm_AVL = CMp (the apex moment of the normal "
               "force); CL_alpha ~ Kp at alpha = 1 deg; ground rows: ratio CL_AVL(h/b)/CL_AVL(free air) vs "
               "'ratio_to_oge'";
  out.tolerance = "tol = the data set's stated uncertainty + " + std::string(kPeerAllowanceReason);
  for (Engine e : kEngines) {
    EngineRun run;
    run.engine = e;
    run.setup = "lattice of each row (20 x 20 cosine / 5 x 4 uniform); flat wake, " + wake_setup(e);
    std::string why;
    for (std::size_t r = 0; r < ds.rows.size(); ++r) {
      if (cls[r].status == RowStatus::excluded) continue;
      const Row& row = ds.rows[r];
      const std::string q = cell(row, ds.quantity_column);
      const auto v = number(row, ds.value_column);
      const auto a = number(row, "alpha_deg");
      if (!v || !a) continue;
      const Lat l = parse_lattice(cell(row, "lattice"));
      Spec s;
      s.le_sweep_deg = sweep;
      s.chordwise = l.nc;
      s.spanwise = l.ns;
      s.spacing = l.sp;
      s.wake = WakeModel::flat;
      s.alpha_deg = {q == "CL_alpha_per_rad" ? 1.0 : *a};
      const std::string no = cannot_run(e, s, runner);
      if (!no.empty()) {
        why = no;
        continue;
      }
      ComparedPoint p;
      p.x = *a;
      p.separate = cls[r].status == RowStatus::separate;
      p.separate_rule = rule_text(ds, cls[r]);
      const std::string model = cell(row, "model"), ground = cell(row, "ground"), hb = cell(row, "h_over_b");
      const auto& oge = runner.get(e, s);
      p.ok = oge[0].ok;
      if (q == "CL_alpha_per_rad") {
        p.group = "CL_alpha per rad (" + cell(row, "lattice") + ")";
        p.data = *v;
        p.model = oge[0].loads.Kp;
        p.data_unc = unc(ds, "value", *v);
        p.tol = p.data_unc + kPeerAllowanceKp * std::fabs(*v);
      } else if ((q == "CL" || q == "CM_apex") && ground == "OGE") {
        p.group = q + " free air, model " + model;
        p.data = *v;
        p.model = q == "CL" ? avl_lift(oge[0].loads, *a) : oge[0].loads.CM_potential;
        p.data_unc = unc(ds, "value", *v);
        p.tol = p.data_unc + kPeerAllowanceOther * std::fabs(*v);
      } else if (q == "CL" && ground == "GE") {
        const auto ratio = number(row, "ratio_to_oge");
        const auto h = number(row, "h_over_b");
        if (!ratio || !h) continue;
        Spec g = s;
        g.heights = {*h};
        const auto& ge = runner.get(e, g);
        p.group = "CL(h/b)/CL(free air), model " + model + ", alpha " + fmt("%g", *a);
        p.x = *h;
        p.data = *ratio;
        p.ok = p.ok && ge[0].ok;
        p.model = avl_lift(ge[0].loads, *a) / avl_lift(oge[0].loads, *a);
        p.data_unc = unc(ds, "ratio_to_oge", *ratio);
        p.tol = p.data_unc + kPeerAllowanceOther * std::fabs(*ratio - 1.0);
        p.label = "h/b=" + hb + " ";
      } else if (q == "dCL_flap" || q == "dCM_apex_flap") {
        const auto fd = number(row, "flap_deg");
        if (!fd) continue;
        Spec f = s;
        f.te_flap = true;
        f.flap_hinge_local_chord = true;  // AVL's flap: 88 % of the local chord, full span
        f.flap_deg = {0.0, *fd};
        const auto& fr = runner.get(e, f);
        p.group = q + " (" + fmt("%g", *fd) + " deg flap)";
        p.data = *v;
        p.ok = fr[0].ok && fr[1].ok;
        p.model = q == "dCL_flap" ? avl_lift(fr[1].loads, *a) - avl_lift(fr[0].loads, *a)
                                  : fr[1].loads.CM_potential - fr[0].loads.CM_potential;
        p.data_unc = unc(ds, "value", *v);
        p.tol = p.data_unc + kPeerAllowanceOther * std::fabs(*v);
      } else {
        continue;
      }
      // The row's own discretisation error: the same quantity, computed the
      // same way, on the row's lattice triple.
      auto model_on = [&](Engine en, int nc, int ns) -> std::optional<double> {
        Spec t = s;
        t.chordwise = nc;
        t.spanwise = ns;
        if (q == "dCL_flap" || q == "dCM_apex_flap") {
          Spec f = t;
          f.te_flap = true;
          f.flap_hinge_local_chord = true;
          f.flap_deg = {0.0, *number(row, "flap_deg")};
          const auto& fr = runner.get(en, f);
          if (!fr[0].ok || !fr[1].ok) return std::nullopt;
          return q == "dCL_flap" ? avl_lift(fr[1].loads, *a) - avl_lift(fr[0].loads, *a)
                                 : fr[1].loads.CM_potential - fr[0].loads.CM_potential;
        }
        const auto& o = runner.get(en, t);
        if (!o[0].ok) return std::nullopt;
        if (q == "CL_alpha_per_rad") return o[0].loads.Kp;
        if (ground == "OGE") return q == "CL" ? avl_lift(o[0].loads, *a) : o[0].loads.CM_potential;
        Spec g = t;
        g.heights = {*number(row, "h_over_b")};
        const auto& gr = runner.get(en, g);
        if (!gr[0].ok) return std::nullopt;
        return avl_lift(gr[0].loads, *a) / avl_lift(o[0].loads, *a);
      };
      p.disc = row_study(l.nc, l.ns, [&](int nc, int ns) {
        return model_on(e == Engine::port ? Engine::legacy : e, nc, ns);
      });
      p.wake = "flat";
      p.label += q + " " + model + " " + ground + " alpha=" + fmt("%g", *a);
      run.points.push_back(p);
    }
    finish_run(run, why, out);
  }
}

// ---------------------------------------------------------------- closed form
void compare_closed_form(const DataSet& ds, const std::vector<RowClass>& cls, Runner& runner, DataSetComparison& out) {
  out.x_name = "A";
  out.method = "Kp at alpha = 1 deg and Kv at alpha = 10 deg of a pointed delta (tan sweep = 4/A), 5 x 4 lattice, "
               "flat wake, free air; the aspect ratio the solver's planform geometry gives for each tabulated sweep. "
               "Rows at A = 0 (limits) cannot be run and are listed, not compared";
  out.tolerance = "tol = stated uncertainty (value_abs; QUOTED_Kv_A4_abs for the quoted A = 4 Kv) + 5 % model "
                  "allowance (a 5 x 4 lattice at finite A is not the slender limit); the slender CL_alpha rows are "
                  "reported separately as a bound: Kp/(pi A/2) < 1, rising towards 1 as A falls";
  for (Engine e : kEngines) {
    EngineRun run;
    run.engine = e;
    run.setup = "5 x 4, flat wake, " + wake_setup(e);
    for (std::size_t r = 0; r < ds.rows.size(); ++r) {
      if (cls[r].status == RowStatus::excluded) continue;
      const Row& row = ds.rows[r];
      const std::string q = cell(row, "quantity");
      ComparedPoint p;
      p.separate = cls[r].status == RowStatus::separate;
      p.separate_rule = rule_text(ds, cls[r]);
      if (q == "Delta-wing geometry identity") {
        // "0.5/1/1.5/2" and "82.875/75.964/69.444/63.435 deg"
        auto split = [](std::string t) {
          std::vector<double> v;
          std::size_t pos = 0;
          while (pos < t.size()) {
            std::size_t end = t.find('/', pos);
            if (end == std::string::npos) end = t.size();
            try {
              v.push_back(std::stod(t.substr(pos, end - pos)));
            } catch (...) {
            }
            pos = end + 1;
          }
          return v;
        };
        const auto As = split(cell(row, "A")), vs = split(cell(row, "value"));
        // The solver's planform geometry (planform.cpp, via
        // geometry_summary) of a pointed delta with the tabulated sweep must
        // have the tabulated aspect ratio: solver output against the closed
        // form, not the formula against itself. Tolerance: the sweep is
        // printed to 0.0005 deg, and dA/dLambda = -4 / sin^2(Lambda) per rad.
        for (std::size_t k = 0; k < As.size() && k < vs.size(); ++k) {
          ComparedPoint g = p;
          g.group = "A of a pointed delta with the tabulated LE sweep (planform geometry)";
          g.label = "A=" + fmt("%g", As[k]);
          g.x = As[k];
          g.data = As[k];
          Spec gs;
          gs.le_sweep_deg = vs[k];
          gs.alpha_deg = {10.0};
          g.model = geometry_summary(gs.to_case(e == Engine::port ? Engine::legacy : e)).aspect_ratio;
          const double sl = std::sin(vs[k] * kDeg);
          g.tol = 4.0 / (sl * sl) * 0.0005 * kDeg;
          g.data_unc = g.tol;
          g.ok = true;
          run.points.push_back(g);
        }
        continue;
      }
      const auto A = number(row, "A");
      const auto v = number(row, "value");
      if (!A || !v) continue;
      if (*A <= 0.0) continue;  // limits at A = 0: cannot be run
      Spec s;
      s.le_sweep_deg = delta_sweep_deg(*A);
      s.wake = WakeModel::flat;
      const bool kp = q.rfind("CL_alpha", 0) == 0;
      s.alpha_deg = {kp ? 1.0 : 10.0};
      if (!(q.rfind("CL_alpha", 0) == 0 || q.rfind("Kv", 0) == 0)) continue;
      const std::string no = cannot_run(e, s, runner);
      if (!no.empty()) {
        run.available = false;
        run.note = no;
        break;
      }
      const auto& res = runner.get(e, s);
      p.disc = row_study(s.chordwise, s.spanwise, [&](int nc, int ns) -> std::optional<double> {
        Spec t = s;
        t.chordwise = nc;
        t.spanwise = ns;
        const auto& tr = runner.get(e == Engine::port ? Engine::legacy : e, t);
        if (!tr[0].ok) return std::nullopt;
        return kp ? tr[0].loads.Kp : tr[0].loads.Kv;
      });
      p.wake = "flat";
      p.group = kp ? "Kp vs pi A/2 (bound)" : "Kv (delta)";
      p.label = q + " A=" + fmt("%g", *A);
      p.x = *A;
      p.data = *v;
      p.ok = res[0].ok;
      p.model = kp ? res[0].loads.Kp : res[0].loads.Kv;
      const std::string origin = cell(row, "value_origin");
      p.data_unc = origin == "QUOTED" ? ds.uncertainty.count("QUOTED_Kv_A4_abs") ? ds.uncertainty.at("QUOTED_Kv_A4_abs") : 0.05
                                      : unc(ds, "value", *v);
      p.tol = p.data_unc + 0.05 * std::fabs(*v);
      run.points.push_back(p);
    }
    if (run.available && run.points.empty()) {
      run.available = false;
      run.note = "no comparable rows";
    }
    out.runs.push_back(run);
  }
}


// The lattice of a set-up text ("10 x 9 ...", "lattice of each row" -> 0).
int panels_of(const std::string& setup) {
  std::smatch m;
  static const std::regex re("^([0-9]+) x ([0-9]+)");
  return std::regex_search(setup, m, re) ? std::stoi(m[1]) * std::stoi(m[2]) : 0;
}

const ComparedPoint* same_point(const EngineRun& run, const ComparedPoint& p) {
  for (const auto& q : run.points)
    if (q.label == p.label && q.group == p.group && q.ok) return &q;
  return nullptr;
}

// A reason for every miss, from facts the comparison has: the method
// baseline at the point, the same engine on a finer lattice, the other
// variant on the same set-up.
std::string miss_reason(const DataSetComparison& c, const EngineRun& run, const ComparedPoint& p) {
  const double err = p.model - p.data;
  std::string r;
  if (p.baseline) {
    const double be = *p.baseline - p.data;
    if (std::fabs(be) > p.tol)
      return "the suction analogy itself misses this point (baseline error " + fmt("%+.4f", be) + ", tol " +
             fmt("%.4f", p.tol) + "): a limit of the attached-vortex model, not of this engine";
    r = "baseline error " + fmt("%+.4f", be) + " (" + fmt("%.0f", 100.0 * std::fabs(be) / p.tol) + " % of tol)";
    if (std::fabs(be) > 0.75 * p.tol) r += ": a point the suction analogy barely meets either";
    if (p.baseline_potential && p.data < *p.baseline_potential)
      r += " - the measured CL is below the potential lift alone (baseline Kp sin a cos^2 a = " +
           fmt("%.4f", *p.baseline_potential) +
           "), i.e. under the attached-flow slope, which no suction-analogy model can reach (reading or "
           "zero offset of the data, or a low-alpha viscous effect)";
  }
  // Same engine on a finer lattice.
  for (const auto& o : c.runs) {
    if (&o == &run || o.engine != run.engine || !o.available || panels_of(o.setup) <= panels_of(run.setup)) continue;
    if (const ComparedPoint* q = same_point(o, p)) {
      const double oe = q->model - q->data;
      r += std::string(r.empty() ? "" : "; ") + "on " + o.setup.substr(0, o.setup.find(',')) + " the same engine gives " +
           fmt("%+.4f", oe) +
           (std::fabs(oe) <= q->tol ? " (within tol): lattice resolution - the coarse lattice's Kp and Kv lie above "
                                      "their converged values (lattice-convergence plot)"
                                    : " (still outside)");
      break;
    }
  }
  // The other variant on the same set-up.
  for (const auto& o : c.runs) {
    if (&o == &run || lattice_setup(o.setup) != lattice_setup(run.setup) || !o.available || o.engine == run.engine || o.engine == Engine::port ||
        run.engine == Engine::port)
      continue;
    if (const ComparedPoint* q = same_point(o, p)) {
      const double oe = q->model - q->data;
      if (std::fabs(oe) <= q->tol && run.engine == Engine::legacy)
        r += std::string(r.empty() ? "" : "; ") + "the reference variant is within tol here (" + fmt("%+.4f", oe) +
             "): a quirk of the 1990 program (QUIRKS.md; section 6 gives each quirk's effect)";
      else if (std::fabs(oe) > q->tol)
        r += std::string(r.empty() ? "" : "; ") + engine_name(o.engine) + " misses too (" + fmt("%+.4f", oe) +
             "): a modelling difference shared by both variants";
      else
        r += std::string(r.empty() ? "" : "; ") + engine_name(o.engine) + " is within tol (" + fmt("%+.4f", oe) + ")";
      break;
    }
  }
  if (c.ds && c.ds->kind == "peer_program" && r.find("quirk") == std::string::npos)
    r += std::string(r.empty() ? "" : "; ") + "code-to-code difference beyond the allowance, not explained further here";
  if (r.empty()) r = "error " + fmt("%+.4f", err) + " beyond tol " + fmt("%.4f", p.tol) + "; no explanation recorded";
  return r;
}

void explain_and_judge(DataSetComparison& c) {
  for (auto& run : c.runs)
    for (auto& p : run.points)
      if (p.miss()) p.reason = miss_reason(c, run, p);
  for (auto& run : c.runs) {
    if (!run.available) {
      run.verdict = "not run";
      run.pass = false;
      continue;
    }
    std::vector<const ComparedPoint*> main;
    int misses = 0;
    for (const auto& p : run.points)
      if (!p.separate && p.ok) {
        main.push_back(&p);
        misses += p.miss() ? 1 : 0;
      }
    const std::string pts = misses == 0 ? (main.size() == 1 ? std::string("the 1 point within tol")
                                                            : "all " + std::to_string(main.size()) + " points within tol")
                                        : std::to_string(misses) + " of " + std::to_string(main.size()) +
                                              " points outside tol (listed with reasons in section 2)";
    const auto checks = baseline_checks(run);
    if (!checks.empty()) {
      bool all = true;
      std::string t;
      for (const auto& k : checks) {
        all = all && k.pass;
        t += (t.empty() ? "" : "; ") + k.group + " RMS " + fmt("%.4f", k.rms) + (k.pass ? " <= " : " > ") +
             fmt("%.4f", k.baseline_rms) + " + GCI " + fmt("%.4f", k.margin);
      }
      run.pass = all;
      run.verdict = std::string(all ? "**pass**" : "**fail**") + " (" + t + "); " + pts;
    } else {
      run.pass = misses == 0 && !main.empty();
      run.verdict = std::string(run.pass ? "**pass**" : "**fail**") + ": " + pts;
    }
  }
}
}  // namespace

std::vector<BaselineCheck> baseline_checks(const EngineRun& run) {
  std::map<std::string, std::vector<const ComparedPoint*>> by;
  for (const auto& p : run.points)
    if (!p.separate && p.ok && p.baseline) by[p.label.substr(0, p.label.find(' '))].push_back(&p);
  std::vector<BaselineCheck> out;
  for (const auto& [g, pts] : by) {
    BaselineCheck k;
    k.group = g;
    double s = 0.0, b = 0.0, g2 = 0.0;
    bool all_gci = true;
    for (const auto* p : pts) {
      s += (p->model - p->data) * (p->model - p->data);
      b += (*p->baseline - p->data) * (*p->baseline - p->data);
      if (p->gci) g2 += *p->gci * *p->gci;
      all_gci = all_gci && p->gci.has_value();
    }
    k.n = static_cast<int>(pts.size());
    k.rms = std::sqrt(s / k.n);
    k.baseline_rms = std::sqrt(b / k.n);
    k.margin = std::sqrt(g2 / k.n);
    // Without a GCI at every point the margin is not known: no pass.
    k.pass = all_gci && k.rms <= k.baseline_rms + k.margin;
    out.push_back(k);
  }
  return out;
}

Stats stats(const std::vector<const ComparedPoint*>& pts) {
  Stats s;
  double sum2 = 0.0, sum = 0.0;
  bool first = true;
  for (const auto* p : pts) {
    if (!p->ok) continue;
    const double err = p->model - p->data;
    ++s.n;
    sum2 += err * err;
    sum += err;
    s.max_abs = std::max(s.max_abs, std::fabs(err));
    if (p->data != 0.0) s.max_rel = std::max(s.max_rel, std::fabs(err / p->data));
    if (std::fabs(err) <= p->tol) ++s.within;
    s.xmin = first ? p->x : std::min(s.xmin, p->x);
    s.xmax = first ? p->x : std::max(s.xmax, p->x);
    first = false;
  }
  if (s.n > 0) {
    s.rms = std::sqrt(sum2 / s.n);
    s.bias = sum / s.n;
  }
  return s;
}

DataSetComparison compare_dataset(const DataSet& ds, Runner& runner, const std::vector<DataSet>& all) {
  DataSetComparison out;
  out.ds = &ds;
  const auto cls = classify(ds);
  count_rules(ds, cls, out);
  if (ds.kind == "paper_claim") {
    out.not_compared = "paper claims: checked claim by claim in the paper-claims section";
  } else if (is_cl_alpha_experiment(ds)) {
    compare_experiment(ds, cls, runner, out, all);
  } else if (is_wide_delta_peer(ds)) {
    compare_wide_peer(ds, cls, runner, out);
  } else if (is_long_peer(ds)) {
    compare_long_peer(ds, cls, runner, out);
  } else if (ds.kind == "closed_form") {
    compare_closed_form(ds, cls, runner, out);
  } else if (ds.geometry.count("planform") && ds.geometry.at("planform") == "rectangular") {
    compare_rectangular(ds, cls, runner, out);
  } else {
    out.not_compared = "no comparison is defined for this data set's kind/quantities; it was discovered and its "
                       "rules applied (row counts above)";
  }
  if (out.verdict_rule.empty()) out.verdict_rule = "all compared points within the per-point tolerance";
  explain_and_judge(out);
  return out;
}

}  // namespace vlmfig::report
