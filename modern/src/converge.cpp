// converge.cpp - see converge.hpp.
#include "vlmfig/converge.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "vlmfig/lifting_line.hpp"

namespace vlmfig {
namespace {

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

bool tiny(double e, double scale) { return std::fabs(e) <= kRoundOffRel * scale + 1e-300; }

// Observed order of the triple (f1 finest, f2, f3 coarsest) on ratios r21,
// r32; nullopt when not monotone or diverging. Celik et al. (2008) eq. 3.
std::optional<double> observed_order(double f1, double f2, double f3, double r21, double r32, bool& oscillatory,
                                     bool& diverging) {
  const double e21 = f2 - f1, e32 = f3 - f2;
  oscillatory = diverging = false;
  if (e21 == 0.0 || e32 == 0.0) return std::nullopt;
  const double q = e32 / e21;
  if (q < 0.0) {
    oscillatory = true;
    return std::nullopt;
  }
  const double lr = std::log(std::fabs(q));
  double p = lr / std::log(r21);  // constant-ratio value as the start
  if (std::fabs(r21 - r32) > 1e-12 * r21) {
    for (int it = 0; it < 200; ++it) {
      const double qp = std::log((std::pow(r21, p) - 1.0) / (std::pow(r32, p) - 1.0));
      const double np = (lr + qp) / std::log(r21);
      if (!std::isfinite(np)) break;
      const bool done = std::fabs(np - p) < 1e-12 * std::max(1.0, std::fabs(p));
      p = np;
      if (done) break;
    }
  }
  if (!(p > 0.0) || !std::isfinite(p)) {
    diverging = true;
    return std::nullopt;
  }
  return p;
}

double gci(double f_fine, double f_coarse, double r, double p, double fs) {
  return fs * std::fabs((f_coarse - f_fine) / f_fine) / (std::pow(r, p) - 1.0);
}

}  // namespace

std::string to_string(ConvergenceStatus s) {
  switch (s) {
    case ConvergenceStatus::asymptotic: return "in the asymptotic range";
    case ConvergenceStatus::not_asymptotic: return "not in the asymptotic range";
    case ConvergenceStatus::not_verified: return "monotone, asymptotic range not verified";
    case ConvergenceStatus::oscillatory: return "not in the asymptotic range (oscillating)";
    case ConvergenceStatus::diverging: return "not in the asymptotic range (change grows with refinement)";
    case ConvergenceStatus::round_off: return "converged to round-off";
    case ConvergenceStatus::not_computed: return "not computed";
  }
  return "?";
}

std::vector<LatticeSize> parse_lattice_list(const std::string& text) {
  std::vector<LatticeSize> out;
  static const std::regex item("^\\s*([0-9]+)\\s*[xX]\\s*([0-9]+)\\s*$");
  std::string cur;
  auto flush = [&] {
    if (cur.find_first_not_of(" \t") == std::string::npos) {
      cur.clear();
      return;
    }
    std::smatch m;
    if (!std::regex_match(cur, m, item))
      throw InputError("--lattices = " + cur + ": each lattice must be CHORDWISExSPANWISE, e.g. 8x8");
    LatticeSize l{std::stoi(m[1]), std::stoi(m[2])};
    if (l.chordwise < 1 || l.spanwise < 1)
      throw InputError("--lattices = " + cur + ": chordwise and spanwise must be >= 1");
    out.push_back(l);
    cur.clear();
  };
  for (char ch : text) {
    if (ch == ',' || ch == ';' || ch == ' ') {
      flush();
    } else {
      cur += ch;
    }
  }
  flush();
  return out;
}

std::optional<double> centre_of_pressure(double CL, double CM, double moment_x, double cref) {
  if (CL == 0.0) return std::nullopt;
  return moment_x - CM * cref / CL;
}

bool PointConvergence::all_asymptotic() const {
  return std::all_of(quantities.begin(), quantities.end(),
                     [](const QuantityConvergence& q) { return in_asymptotic_range(q.status); });
}

QuantityConvergence estimate(const std::string& name, const std::vector<double>& values, const std::vector<double>& h) {
  QuantityConvergence q;
  q.name = name;
  for (double v : values) q.values.push_back(v);
  const std::size_t n = values.size();
  if (n < 2 || h.size() != n) return q;
  // 1 = finest.
  const double f1 = values[n - 1], f2 = values[n - 2];
  const double r21 = h[n - 2] / h[n - 1];
  double scale = 0.0;
  for (double v : values) scale = std::max(scale, std::fabs(v));
  if (tiny(f2 - f1, scale)) {
    q.status = ConvergenceStatus::round_off;
    q.limit = f1;
    q.gci_fine = 0.0;
    q.gci_abs = 0.0;
    return q;
  }
  if (n == 2) {
    q.order = kAssumedOrder;
    q.order_assumed = true;
    q.safety_factor = kSafetyFactorTwo;
    const double rp = std::pow(r21, kAssumedOrder);
    q.limit = (rp * f1 - f2) / (rp - 1.0);
    if (f1 != 0.0) {
      q.gci_fine = gci(f1, f2, r21, kAssumedOrder, kSafetyFactorTwo);
      q.gci_abs = *q.gci_fine * std::fabs(f1);
    }
    q.status = ConvergenceStatus::not_verified;
    return q;
  }
  const double f3 = values[n - 3];
  const double r32 = h[n - 3] / h[n - 2];
  bool osc = false, div = false;
  const auto p = observed_order(f1, f2, f3, r21, r32, osc, div);
  if (!p) {
    q.status = osc ? ConvergenceStatus::oscillatory : ConvergenceStatus::diverging;
    return q;
  }
  q.order = *p;
  const double rp = std::pow(r21, *p);
  q.limit = (rp * f1 - f2) / (rp - 1.0);
  if (f1 != 0.0) {
    q.gci_fine = gci(f1, f2, r21, *p, kSafetyFactorThree);
    q.gci_abs = *q.gci_fine * std::fabs(f1);
  } else {
    q.gci_abs = kSafetyFactorThree * std::fabs(f2 - f1) / (rp - 1.0);
  }
  if (n == 3) {
    q.status = ConvergenceStatus::not_verified;
    return q;
  }
  const double f4 = values[n - 4];
  const double r43 = h[n - 4] / h[n - 3];
  bool osc2 = false, div2 = false;
  const auto pc = observed_order(f2, f3, f4, r32, r43, osc2, div2);
  if (!pc) {
    // The finest triple is monotone, the coarser one is not: the coarse
    // lattices are not in the range where one order describes the error.
    q.status = ConvergenceStatus::not_asymptotic;
    return q;
  }
  q.order_coarse = *pc;
  if (f1 != 0.0 && f2 != 0.0) {
    const double g32 = gci(f2, f3, r32, *pc, kSafetyFactorThree);
    const double g21 = gci(f1, f2, r21, *pc, kSafetyFactorThree);
    q.asymptotic_ratio = g32 / (std::pow(r21, *pc) * g21);
    q.status = std::fabs(*q.asymptotic_ratio - 1.0) <= kAsymptoticBand ? ConvergenceStatus::asymptotic
                                                                        : ConvergenceStatus::not_asymptotic;
  } else {
    q.status = ConvergenceStatus::not_verified;
  }
  return q;
}

ConvergenceStudy converge(const Case& base, std::vector<LatticeSize> lattices) {
  return converge(base, std::move(lattices), ConvergeProgress{});
}

ConvergenceStudy converge(const Case& base, std::vector<LatticeSize> lattices, const ConvergeProgress& on_point) {
  if (lattices.size() < 2) throw InputError("--lattices: at least two lattices are needed for a convergence study");
  std::stable_sort(lattices.begin(), lattices.end(),
                   [](const LatticeSize& a, const LatticeSize& b) { return a.panels() < b.panels(); });
  for (std::size_t i = 1; i < lattices.size(); ++i)
    if (lattices[i].panels() == lattices[i - 1].panels())
      throw InputError("--lattices: " + std::to_string(lattices[i - 1].chordwise) + "x" +
                       std::to_string(lattices[i - 1].spanwise) + " and " + std::to_string(lattices[i].chordwise) +
                       "x" + std::to_string(lattices[i].spanwise) +
                       " have the same panel count (the refinement ratio would be 1)");
  ConvergenceStudy st;
  st.title = base.title;
  st.variant = base.model.variant;
  st.spacing = effective_lattice(base).spacing;
  st.wake = base.wake.model;
  st.lattices = lattices;
  for (const auto& l : lattices) st.h.push_back(1.0 / std::sqrt(static_cast<double>(l.panels())));
  std::vector<Result> runs;
  for (const auto& l : lattices) {
    Case c = base;
    c.lattice.chordwise = l.chordwise;
    c.lattice.spanwise = l.spanwise;
    c.lattice.spacing = st.spacing;
    c.derivatives.alpha = true;
    c.derivatives.flaps = !c.flaps.empty();
    const auto issues = validate(c);
    if (!issues.empty()) {
      // Built piecewise: GCC 12 at -O3 reports a false -Wrestrict on the
      // chained operator+ (GCC bug 105329), as in case.cpp.
      std::string msg = "lattice ";
      msg += std::to_string(l.chordwise);
      msg += 'x';
      msg += std::to_string(l.spanwise);
      msg += ':';
      for (const auto& i : issues) {
        msg += ' ';
        msg += describe(i);
        msg += ';';
      }
      throw InputError(msg);
    }
    AnalysisHooks hooks;
    const std::size_t li = runs.size(), npts = operating_points(c).size();
    std::size_t done = 0;
    if (on_point) hooks.on_point = [&](const PointResult&) { on_point(li, ++done, npts); };
    runs.push_back(analyze_case(c, hooks));  // [model] method: lattice or lifting line
  }
  st.reference_chord = runs.front().reference_chord;
  st.moment_x = runs.front().moment_x;
  const std::size_t npts = runs.front().points.size();
  const std::size_t nflaps = base.flaps.size();
  for (std::size_t k = 0; k < npts; ++k) {
    PointConvergence pc;
    pc.index = runs.front().points[k].index;
    pc.point = runs.front().points[k].point;
    // name -> value per lattice
    std::vector<std::pair<std::string, std::vector<std::optional<double>>>> cols;
    auto col = [&](const std::string& name) -> std::vector<std::optional<double>>& {
      for (auto& c : cols)
        if (c.first == name) return c.second;
      cols.push_back({name, {}});
      return cols.back().second;
    };
    for (const Result& r : runs) {
      const PointResult& p = r.points[k];
      pc.wake.push_back(p.wake);
      pc.rcond.push_back(p.rcond);
      const Loads& L = p.loads;
      col("CL").push_back(L.CL);
      col("CL_p").push_back(L.CL_potential);
      col("CL_v").push_back(L.CL_vortex);
      col("CM").push_back(L.CM);
      col("x_cp").push_back(centre_of_pressure(L.CL, L.CM, r.moment_x, r.reference_chord));
      col("Kp").push_back(L.Kp);
      col("Kv").push_back(L.Kv);
      // Issue 23: the vortex moment, the drag and the side edge.
      col("CM_v").push_back(L.CM_vortex);
      col("CD").push_back(L.CD);
      col("CDi").push_back(L.CDi);
      col("CDi_trefftz").push_back(L.CDi_trefftz);
      col("e").push_back(L.e);
      col("Kv_se").push_back(L.Kv_se);
      const Derivatives d = p.derivatives.value_or(Derivatives{});
      col("dCL_dalpha").push_back(d.dCL_dalpha_per_deg);
      col("dCM_dalpha").push_back(d.dCM_dalpha_per_deg);
      for (std::size_t f = 0; f < nflaps; ++f) {
        std::string i = "[";  // piecewise: the same false -Wrestrict as above
        i += std::to_string(f);
        i += ']';
        col("dCL_ddelta" + i).push_back(f < d.dCL_ddelta_per_deg.size() ? std::optional<double>(d.dCL_ddelta_per_deg[f])
                                                                         : std::nullopt);
        col("dCM_ddelta" + i).push_back(f < d.dCM_ddelta_per_deg.size() ? std::optional<double>(d.dCM_ddelta_per_deg[f])
                                                                         : std::nullopt);
      }
      if (base.derivatives.pitch_rate) {  // the case's own request (the legacy variant has none)
        col("dCL_dqhat").push_back(d.dCL_dqhat);
        col("dCM_dqhat").push_back(d.dCM_dqhat);
      }
    }
    for (const auto& [name, vals] : cols) {
      const bool all = std::all_of(vals.begin(), vals.end(), [](const auto& v) { return v && std::isfinite(*v); });
      QuantityConvergence q;
      if (all) {
        std::vector<double> v;
        for (const auto& x : vals) v.push_back(*x);
        q = estimate(name, v, st.h);
      } else {
        q.name = name;
        q.values = vals;
      }
      pc.quantities.push_back(q);
    }
    st.points.push_back(std::move(pc));
  }
  return st;
}

// ------------------------------------------------------------------ writers
namespace {
nlohmann::json opt(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }
}  // namespace

std::string quantity_unit(const std::string& name) {
  if (name.rfind("d", 0) == 0 && name.find("_d") != std::string::npos) return "1/deg";
  if (name == "Kp") return "1/rad";
  if (name == "x_cp") return "case length unit";
  return "1";
}

std::string write_convergence_json(const ConvergenceStudy& s) {
  using nlohmann::json;
  json j;
  j["title"] = s.title;
  j["variant"] = std::string(to_string(s.variant));
  j["spacing"] = s.spacing == Spacing::cosine ? "cosine" : "uniform";
  j["wake"] = std::string(to_string(s.wake));
  j["method"] = {
      {"cell_size", "h = 1/sqrt(chordwise x spanwise)"},
      {"order", "Celik et al. (2008) iteration on the three finest lattices"},
      {"gci", "Roache GCI of the finest lattice, relative: Fs |f2 - f1| / |f1| / (r21^p - 1)"},
      {"safety_factor_three_or_more", kSafetyFactorThree},
      {"safety_factor_two", kSafetyFactorTwo},
      {"assumed_order_two_lattices", kAssumedOrder},
      {"asymptotic_test",
       "4+ lattices: R = GCI_32 / (r21^p GCI_21) with p of the triple (2,3,4), |R - 1| <= " + fmt("%.2f", kAsymptoticBand) +
           " (Fs - 1)"},
      {"round_off_relative", kRoundOffRel}};
  json lat = json::array();
  for (std::size_t i = 0; i < s.lattices.size(); ++i)
    lat.push_back({{"chordwise", s.lattices[i].chordwise}, {"spanwise", s.lattices[i].spanwise}, {"h", s.h[i]}});
  j["lattices"] = lat;
  j["reference_chord"] = s.reference_chord;
  j["moment_x"] = s.moment_x;
  json pts = json::array();
  for (const auto& p : s.points) {
    json jp;
    jp["index"] = p.index;
    jp["alpha_deg"] = p.point.alpha_deg;
    jp["height_over_span"] = opt(p.point.height_over_span);
    jp["flap_deflections_deg"] = p.point.flap_deflections_deg;
    json w = json::array();
    for (std::size_t i = 0; i < p.wake.size(); ++i)
      w.push_back({{"converged", p.wake[i].converged},
                   {"iterations", p.wake[i].iterations},
                   {"residual_deg", p.wake[i].residual_deg},
                   {"rcond", p.rcond[i]}});
    jp["runs"] = w;
    jp["all_in_asymptotic_range"] = p.all_asymptotic();
    json qs = json::object();
    for (const auto& q : p.quantities) {
      json jq;
      json v = json::array();
      for (const auto& x : q.values) v.push_back(opt(x));
      jq["values"] = v;
      jq["unit"] = quantity_unit(q.name);
      jq["richardson_limit"] = opt(q.limit);
      jq["observed_order"] = opt(q.order);
      jq["order_assumed"] = q.order_assumed;
      jq["observed_order_coarser_triple"] = opt(q.order_coarse);
      jq["gci_fine_relative"] = opt(q.gci_fine);
      jq["gci_fine_abs"] = opt(q.gci_abs);
      jq["safety_factor"] = q.safety_factor;
      jq["asymptotic_ratio"] = opt(q.asymptotic_ratio);
      jq["verdict"] = to_string(q.status);
      jq["in_asymptotic_range"] = in_asymptotic_range(q.status);
      qs[q.name] = jq;
    }
    jp["quantities"] = qs;
    pts.push_back(jp);
  }
  j["points"] = pts;
  return j.dump(2) + "\n";
}

std::string write_convergence_table(const ConvergenceStudy& s) {
  std::string out = "# lattice convergence: " + s.title + " (" + std::string(to_string(s.variant)) + " variant, " +
                    (s.spacing == Spacing::cosine ? "cosine" : "uniform") + " spacing, " +
                    std::string(to_string(s.wake)) + " wake)\n";
  out += "# GCI: Roache, Fs " + fmt("%.2f", kSafetyFactorThree) + " (3+ lattices) / " + fmt("%.1f", kSafetyFactorTwo) +
         " (2); asymptotic: |GCI_32/(r^p GCI_21) - 1| <= " + fmt("%.2f", kAsymptoticBand) + " with 4+ lattices\n";
  for (const auto& p : s.points) {
    out += "\npoint " + std::to_string(p.index) + ": alpha " + fmt("%g", p.point.alpha_deg) + " deg, h/b " +
           (p.point.height_over_span ? fmt("%g", *p.point.height_over_span) : std::string("free air"));
    for (std::size_t f = 0; f < p.point.flap_deflections_deg.size(); ++f)
      out += ", flap[" + std::to_string(f) + "] " + fmt("%g", p.point.flap_deflections_deg[f]) + " deg";
    out += "\n";
    char line[512];
    std::snprintf(line, sizeof line, "%-15s", "quantity");
    out += line;
    for (const auto& l : s.lattices) {
      std::snprintf(line, sizeof line, " %12s", (std::to_string(l.chordwise) + "x" + std::to_string(l.spanwise)).c_str());
      out += line;
    }
    std::snprintf(line, sizeof line, " %12s %6s %9s %7s  %s\n", "limit", "p", "GCI %", "R", "verdict");
    out += line;
    for (const auto& q : p.quantities) {
      std::snprintf(line, sizeof line, "%-15s", q.name.c_str());
      out += line;
      for (const auto& v : q.values) {
        std::snprintf(line, sizeof line, " %12s", v ? fmt("%.6g", *v).c_str() : "-");
        out += line;
      }
      std::snprintf(line, sizeof line, " %12s %6s %9s %7s  %s\n", q.limit ? fmt("%.6g", *q.limit).c_str() : "-",
                    q.order ? (fmt("%.2f", *q.order) + (q.order_assumed ? "*" : "")).c_str() : "-",
                    q.gci_fine ? fmt("%.3g", 100.0 * *q.gci_fine).c_str() : "-",
                    q.asymptotic_ratio ? fmt("%.3f", *q.asymptotic_ratio).c_str() : "-", to_string(q.status).c_str());
      out += line;
    }
    out += "wake:";
    for (std::size_t i = 0; i < p.wake.size(); ++i)
      out += std::string(i ? "," : "") + " " +
             (p.wake[i].model == WakeModel::flat
                  ? std::string("flat")
                  : std::string(p.wake[i].converged ? "converged" : "NOT converged") + " (" +
                        std::to_string(p.wake[i].iterations) + " solves, residual " +
                        fmt("%.3g", p.wake[i].residual_deg) + " deg)");
    out += "\n";
  }
  return out;
}

}  // namespace vlmfig
