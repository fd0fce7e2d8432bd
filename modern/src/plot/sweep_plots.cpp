// plot/sweep_plots.cpp - see plot/sweep_plots.hpp.
#include "vlmfig/plot/sweep_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "vlmfig/io/files.hpp"
#include "vlmfig/io/writers.hpp"
#include "vlmfig/plot/svg.hpp"
#include "vlmfig/report/dataset.hpp"

namespace vlmfig::plot {
namespace {

using nlohmann::json;

struct Pt {
  double alpha = 0, CL = 0, CLp = 0, CLv = 0, CM = 0;
  std::optional<double> CD, CDi_trefftz;  // absent in results without drag (older or lifting-line)
  std::optional<double> hb;
  std::vector<double> flaps;
  std::vector<double> dCL_ddelta, dCM_ddelta;  // empty when absent
};

double num(const json& j, const char* key, std::size_t i) {
  if (!j.contains(key) || !j.at(key).is_number())
    throw std::runtime_error("points[" + std::to_string(i) + "]." + key + " is missing or not a number");
  return j.at(key).get<double>();
}

std::vector<Pt> read_points(const json& doc) {
  if (!doc.is_object() || !doc.contains("schema") || doc.at("schema") != io::kResultSchema)
    throw std::runtime_error(std::string("schema: not a ") + io::kResultSchema + " document");
  if (!doc.contains("points") || !doc.at("points").is_array()) throw std::runtime_error("points: missing or not an array");
  std::vector<Pt> pts;
  const json& arr = doc.at("points");
  for (std::size_t i = 0; i < arr.size(); ++i) {
    const json& p = arr[i];
    Pt q;
    q.alpha = num(p, "alpha_deg", i);
    q.CL = num(p, "CL", i);
    q.CLp = num(p, "CL_potential", i);
    q.CLv = num(p, "CL_vortex", i);
    q.CM = num(p, "CM", i);
    if (p.contains("CD") && p.at("CD").is_number()) q.CD = p.at("CD").get<double>();
    if (p.contains("CDi_trefftz") && p.at("CDi_trefftz").is_number()) q.CDi_trefftz = p.at("CDi_trefftz").get<double>();
    if (p.contains("height_over_span") && p.at("height_over_span").is_number())
      q.hb = p.at("height_over_span").get<double>();
    if (p.contains("flap_deflections_deg") && p.at("flap_deflections_deg").is_array())
      for (const json& d : p.at("flap_deflections_deg")) q.flaps.push_back(d.get<double>());
    if (p.contains("derivatives") && p.at("derivatives").is_object()) {
      const json& d = p.at("derivatives");
      if (d.contains("dCL_ddelta_per_deg") && d.contains("dCM_ddelta_per_deg"))
        for (std::size_t f = 0; f < d.at("dCL_ddelta_per_deg").size() && f < d.at("dCM_ddelta_per_deg").size(); ++f) {
          q.dCL_ddelta.push_back(d.at("dCL_ddelta_per_deg")[f].get<double>());
          q.dCM_ddelta.push_back(d.at("dCM_ddelta_per_deg")[f].get<double>());
        }
    }
    pts.push_back(std::move(q));
  }
  return pts;
}

std::string g(double v) {  // labels
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  std::string s = b;
  if (s == "-0") s = "0";
  return s;
}
std::string id_num(double v) {  // ids: no '-' ambiguity
  std::string s = g(v);
  for (char& c : s)
    if (c == '-') c = 'm';
  return s;
}

std::string flaps_label(const std::vector<double>& f) {
  if (f.empty()) return "";
  // The deflection(s) of the setting, in [[flaps]] order ("flap #n" names
  // a flap, "delta" its deflection).
  std::string s = "delta = ";
  for (std::size_t i = 0; i < f.size(); ++i) s += (i ? "/" : "") + g(f[i]);
  return s + " deg";
}
std::string flaps_id(const std::vector<double>& f) {
  std::string s;
  for (double d : f) s += "_f" + id_num(d);
  return s;
}

// Groups in order of first appearance (the sweep order), members in order.
template <class Key>
std::vector<std::pair<Key, std::vector<std::size_t>>> group_by(const std::vector<Pt>& pts, Key (*key)(const Pt&)) {
  std::vector<std::pair<Key, std::vector<std::size_t>>> out;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Key k = key(pts[i]);
    auto it = std::find_if(out.begin(), out.end(), [&](const auto& e) { return e.first == k; });
    if (it == out.end()) out.push_back({k, {i}});
    else it->second.push_back(i);
  }
  return out;
}

struct SettingKey {  // (h/b, flaps)
  std::optional<double> hb;
  std::vector<double> flaps;
  bool operator==(const SettingKey&) const = default;
};
SettingKey setting_of(const Pt& p) { return {p.hb, p.flaps}; }

struct AlphaKey {  // (alpha, flaps)
  double alpha;
  std::vector<double> flaps;
  bool operator==(const AlphaKey&) const = default;
};
AlphaKey alpha_of(const Pt& p) { return {p.alpha, p.flaps}; }

std::string setting_label(const SettingKey& k) {
  std::string s = k.hb ? "h/b = " + g(*k.hb) : std::string("free air");
  if (!k.flaps.empty()) s += ", " + flaps_label(k.flaps);
  return s;
}
std::string setting_id(const SettingKey& k) { return (k.hb ? "hb" + id_num(*k.hb) : std::string("free")) + flaps_id(k.flaps); }

bool all_zero(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double d) { return d == 0.0; });
}

std::string unquote(std::string s) {
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
  return s;
}

// Measured CL vs alpha of matching experimental data sets.
std::vector<Series> experiment_overlay(const json& doc, const std::vector<Pt>& pts, const PlotOptions& opt,
                                       std::vector<std::string>& notes) {
  std::vector<Series> out;
  if (opt.data_root.empty()) {
    notes.push_back("experimental overlay: no repository root (validation_data/) found; pass --data-root");
    return out;
  }
  const bool free_clean = std::any_of(pts.begin(), pts.end(), [](const Pt& p) { return !p.hb && all_zero(p.flaps); });
  if (!free_clean) {
    notes.push_back("experimental overlay: none (no free-air point with all flaps at zero)");
    return out;
  }
  if (opt.shape && !opt.shape->flat_pointed_delta) {
    notes.push_back("experimental overlay: none (the case is not a flat pointed delta: " + opt.shape->reason + ")");
    return out;
  }
  const json* geo = doc.contains("geometry") ? &doc.at("geometry") : nullptr;
  if (!geo || !geo->contains("aspect_ratio") || !geo->at("aspect_ratio").is_number()) {
    notes.push_back("experimental overlay: none (geometry.aspect_ratio missing from the result)");
    return out;
  }
  const double ar = geo->at("aspect_ratio").get<double>();
  std::vector<report::DataSet> sets;
  try {
    sets = report::discover_datasets(opt.data_root / "validation_data");
  } catch (const std::exception& e) {
    notes.push_back(std::string("experimental overlay: none (") + e.what() + ")");
    return out;
  }
  int color = 6;  // black markers, after the computed series' colours
  for (const report::DataSet& ds : sets) {
    if (ds.kind != "experiment") continue;
    auto gv = [&](const std::map<std::string, std::string>& m, const char* k) {
      auto it = m.find(k);
      return it == m.end() ? std::string() : unquote(it->second);
    };
    if (gv(ds.geometry, "planform").find("pointed_delta") == std::string::npos) continue;
    if (gv(ds.conditions, "ground").rfind("none", 0) != 0) continue;
    const std::string ar_col = gv(ds.geometry, "aspect_ratio_column");
    std::string a_col, cl_col;
    for (const auto& [col, meta] : ds.column_meta) {
      auto q = meta.find("quantity"), r = meta.find("role");
      if (q == meta.end() || r == meta.end()) continue;
      if (unquote(q->second) == "alpha_deg" && unquote(r->second) == "independent") a_col = col;
      if (unquote(q->second) == "CL" && unquote(r->second) == "dependent") cl_col = col;
    }
    if (ar_col.empty() || a_col.empty() || cl_col.empty()) continue;
    const std::vector<report::RowClass> cls = report::classify(ds);
    // Rows of the matching aspect ratio, per series rule (-1: in no rule).
    std::map<int, std::pair<std::vector<std::size_t>, std::vector<std::size_t>>> by_rule;  // compared, separate
    double matched_ar = 0.0;
    for (std::size_t r = 0; r < ds.rows.size(); ++r) {
      const auto a = report::number(ds.rows[r], ar_col);
      if (!a || std::fabs(ar - *a) > kAspectRatioTolerance * *a) continue;
      if (cls[r].status == report::RowStatus::excluded) continue;
      if (!report::number(ds.rows[r], a_col) || !report::number(ds.rows[r], cl_col)) continue;
      matched_ar = *a;
      const int rule = cls[r].series.empty() ? -1 : cls[r].series.front();
      auto& slot = by_rule[rule];
      (cls[r].status == report::RowStatus::separate ? slot.second : slot.first).push_back(r);
    }
    if (by_rule.empty()) continue;
    std::string note = "experimental overlay: " + ds.id + " (A = " + g(matched_ar) + ", result A = " + g(ar) +
                       ", tolerance " + g(100 * kAspectRatioTolerance) + " %)";
    if (!opt.shape) note += "; planform shape not checked (no case: matched on aspect ratio and free air only)";
    notes.push_back(note);
    for (const auto& [rule, rows] : by_rule) {
      const std::string rid = rule >= 0 ? ds.series[static_cast<std::size_t>(rule)].id : std::string("all");
      const std::string rdesc = rule >= 0 ? ds.series[static_cast<std::size_t>(rule)].description : ds.id;
      for (int part = 0; part < 2; ++part) {
        const auto& idx = part == 0 ? rows.first : rows.second;
        if (idx.empty()) continue;
        Series s;
        s.id = "exp_" + ds.id + "_" + rid + (part ? "_separate" : "");
        s.label = "measured: " + rdesc + (part ? " (reported separately)" : "");
        s.style = Style::markers;
        s.hollow = part == 1;
        s.color = color;
        for (std::size_t r : idx) {
          s.x.push_back(*report::number(ds.rows[r], a_col));
          s.y.push_back(*report::number(ds.rows[r], cl_col));
        }
        out.push_back(std::move(s));
      }
      ++color;
    }
  }
  if (out.empty()) notes.push_back("experimental overlay: no data set matches A = " + g(ar) + " in free air");
  return out;
}


// --select: keeps the points every selection admits.
std::vector<Pt> select_points(std::vector<Pt> pts, const std::vector<std::string>& selections) {
  for (const std::string& sel : selections) {
    const std::size_t eq = sel.find('=');
    auto bad = [&](const std::string& why) {
      return std::invalid_argument("--select \"" + sel + "\": " + why +
                                   " (KEY=V[,V...] with KEY alpha, h/b, hb, delta or delta#N; h/b value free for free air)");
    };
    if (eq == std::string::npos || eq == 0 || eq + 1 == sel.size()) throw bad("not KEY=VALUES");
    const std::string key = sel.substr(0, eq);
    std::optional<std::size_t> flap;
    bool any_flap = false;
    if (key == "delta") {
      any_flap = true;
    } else if (key.rfind("delta#", 0) == 0) {
      try {
        std::size_t used = 0;
        const unsigned long n = std::stoul(key.substr(6), &used);
        if (used != key.size() - 6) throw bad("flap number " + key.substr(6) + " is not a whole number");
        flap = n;
      } catch (const std::logic_error&) {
        throw bad("flap number " + key.substr(6) + " is not a whole number");
      }
    } else if (key != "alpha" && key != "h/b" && key != "hb") {
      throw bad("unknown key " + key);
    }
    const bool height = key == "h/b" || key == "hb";
    std::vector<std::optional<double>> values;  // nullopt: free air
    std::istringstream in(sel.substr(eq + 1));
    std::string v;
    while (std::getline(in, v, ',')) {
      if (height && v == "free") {
        values.push_back(std::nullopt);
        continue;
      }
      char* end = nullptr;
      const double d = std::strtod(v.c_str(), &end);
      if (v.empty() || *end != '\0' || !std::isfinite(d)) throw bad("value \"" + v + "\" is not a number");
      values.push_back(d);
    }
    // Typed values are compared to the result's to a relative 1e-9 (a
    // value written with %.17g and retyped with fewer digits).
    auto same = [](double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(b)); };
    auto admits = [&](const Pt& p) {
      for (const auto& want : values) {
        if (height) {
          if (!want ? !p.hb : (p.hb && same(*p.hb, *want))) return true;
        } else if (key == "alpha") {
          if (same(p.alpha, *want)) return true;
        } else if (any_flap) {
          if (!p.flaps.empty() && std::all_of(p.flaps.begin(), p.flaps.end(), [&](double d) { return same(d, *want); }))
            return true;
        } else if (*flap < p.flaps.size() && same(p.flaps[*flap], *want)) {
          return true;
        }
      }
      return false;
    };
    if (flap && std::none_of(pts.begin(), pts.end(), [&](const Pt& p) { return *flap < p.flaps.size(); }))
      throw bad("the result has no flap #" + std::to_string(*flap));
    std::erase_if(pts, [&](const Pt& p) { return !admits(p); });
    if (pts.empty()) throw bad("no point of the result is left");
  }
  return pts;
}

// One visual channel per sweep variable. Series k of the panel (k < n) has
// the value a[k] of the first variable (named a_name) and b[k] of the second;
// values are told apart by their label text, in order of first appearance.
// Both vary: colour for the first, line pattern and marker for the second,
// and the legend lists the values of each (series out of the legend).
// One varies: colour for it, one legend entry per series. The legend title
// names the channels. Series from n on (measured data) keep their own look.
void factor_legend(Panel& p, std::size_t n, const std::vector<std::string>& a, const std::string& a_name,
                   const std::vector<std::string>& b, const std::string& b_name) {
  auto distinct = [](const std::vector<std::string>& v) {
    std::vector<std::string> d;
    for (const std::string& x : v)
      if (std::find(d.begin(), d.end(), x) == d.end()) d.push_back(x);
    return d;
  };
  const std::vector<std::string> da = distinct(a), db = distinct(b);
  auto index = [](const std::vector<std::string>& d, const std::string& x) {
    return static_cast<int>(std::find(d.begin(), d.end(), x) - d.begin());
  };
  const bool va = da.size() > 1, vb = db.size() > 1;
  if (va && vb) {
    p.legend_title = "colour: " + a_name + "; line and marker: " + b_name;
    for (std::size_t i = 0; i < da.size(); ++i) p.legend.push_back({da[i], static_cast<int>(i), 0, -1});
    for (std::size_t j = 0; j < db.size(); ++j) p.legend.push_back({db[j], -1, static_cast<int>(j), static_cast<int>(j)});
    for (std::size_t k = 0; k < n; ++k) {
      p.series[k].color = index(da, a[k]);
      p.series[k].dash = p.series[k].marker = index(db, b[k]);
      p.series[k].in_legend = false;
    }
    if (static_cast<int>(da.size()) > palette_size())
      p.legend_title += " (colours repeat after " + std::to_string(palette_size()) + " values)";
  } else if (va || vb) {
    p.legend_title = "colour: " + (va ? a_name : b_name);
    for (std::size_t k = 0; k < n; ++k) p.series[k].color = va ? index(da, a[k]) : index(db, b[k]);
  }
}

std::string hb_label(const std::optional<double>& hb) { return hb ? "h/b = " + g(*hb) : std::string("free air"); }
constexpr const char* kFlapName = "flap deflection(s) delta";

// The h/b and flap labels of the settings, in order, for factor_legend.
void factor_settings(Panel& p, const std::vector<std::pair<SettingKey, std::vector<std::size_t>>>& settings) {
  std::vector<std::string> a, b;
  for (const auto& [key, idx] : settings) {
    a.push_back(hb_label(key.hb));
    b.push_back(flaps_label(key.flaps));
  }
  factor_legend(p, settings.size(), a, "h/b", b, kFlapName);
}

std::string title_of(const PlotOptions& opt, const std::string& what) {
  return opt.title.empty() ? what : opt.title + ": " + what;
}

}  // namespace

PlanformShape planform_shape(const Case& c) {
  const Planform& p = c.planform;
  auto no = [](std::string r) { return PlanformShape{false, std::move(r)}; };
  if (p.shape != PlanformKind::delta) return no(p.shape == PlanformKind::trapezoid ? "trapezoidal planform" : "elliptic planform");
  if (p.leading_edge_sweep_deg.size() != 1) return no("cranked leading edge");
  if (std::any_of(p.trailing_edge_sweep_deg.begin(), p.trailing_edge_sweep_deg.end(), [](double d) { return d != 0.0; }))
    return no("swept trailing edge");
  if (p.tip_chord != 0.0) return no("tip chord " + g(p.tip_chord));
  if (p.notch_chord && *p.notch_chord != 0.0) return no("notched trailing edge");
  if (p.dihedral_deg != 0.0) return no("dihedral");
  if (!c.surface.empty()) return no("camber or twist");
  return {true, ""};
}

PlotSet make_sweep_plots(const json& doc, const PlotOptions& opt) {
  const std::vector<Pt> pts = select_points(read_points(doc), opt.select);
  PlotSet set;
  if (pts.empty()) {
    for (const char* f : {"cl_alpha.svg", "cm_cl.svg", "drag_polar.svg", "lift_to_drag.svg", "ground_effect.svg",
                          "control_derivatives.svg"})
      set.skipped.push_back(std::string(f) + ": the result has no points");
    return set;
  }
  const auto settings = group_by<SettingKey>(pts, setting_of);
  auto sorted_by_alpha = [&](std::vector<std::size_t> idx) {
    std::stable_sort(idx.begin(), idx.end(), [&](std::size_t a, std::size_t b) { return pts[a].alpha < pts[b].alpha; });
    return idx;
  };
  const bool alpha_sweep = std::any_of(settings.begin(), settings.end(), [&](const auto& s) {
    for (std::size_t i : s.second)
      if (pts[i].alpha != pts[s.second.front()].alpha) return true;
    return false;
  });

  // A panel of one series per (h/b, flap) setting through its points in
  // order of alpha (those `keep` admits) at (x_of, y_of), legend factored.
  auto setting_panel = [&](const std::string& id, const std::string& title, const std::string& x_label,
                           const std::string& y_label, auto x_of, auto y_of, auto keep) {
    Panel p;
    p.id = id;
    p.title = title;
    p.x_label = x_label;
    p.y_label = y_label;
    for (const auto& [key, idx] : settings) {
      Series s;
      s.id = setting_id(key);
      s.label = setting_label(key);
      for (std::size_t i : sorted_by_alpha(idx)) {
        if (!keep(pts[i])) continue;
        s.x.push_back(x_of(pts[i]));
        s.y.push_back(y_of(pts[i]));
      }
      p.series.push_back(std::move(s));
    }
    factor_settings(p, settings);
    return p;
  };
  const auto all = [](const Pt&) { return true; };

  // cl_alpha.svg and cm_cl.svg
  if (alpha_sweep) {
    Figure f;
    f.title = title_of(opt, "lift vs angle of attack");
    f.columns = 3;
    struct Q {
      const char* id;
      const char* label;
      double Pt::*field;
    };
    const Q qs[] = {{"CL", "CL (total)", &Pt::CL}, {"CL_potential", "CL_potential", &Pt::CLp}, {"CL_vortex", "CL_vortex", &Pt::CLv}};
    for (const Q& q : qs) {
      Panel p = setting_panel(
          q.id, q.label, "alpha (deg)", q.label, [](const Pt& t) { return t.alpha; },
          [&](const Pt& t) { return t.*(q.field); }, all);
      if (std::string(q.id) == "CL")
        for (Series& s : experiment_overlay(doc, pts, opt, set.notes)) p.series.push_back(std::move(s));
      f.panels.push_back(std::move(p));
    }
    f.notes = set.notes;
    f.notes.push_back("coefficients on the planform area; lines: vlmfig (" +
                      (doc.contains("variant") && doc.at("variant").is_string() ? doc.at("variant").get<std::string>()
                                                                               : std::string("?")) +
                      " variant)");
    set.files["cl_alpha.svg"] = render_svg(f);

    Figure m;
    m.title = title_of(opt, "pitching moment vs lift");
    Panel p = setting_panel(
        "CM_CL", "CM vs CL", "CL", "CM (positive nose-up)", [](const Pt& t) { return t.CL; },
        [](const Pt& t) { return t.CM; }, all);
    m.panels.push_back(std::move(p));
    if (doc.contains("reference") && doc.at("reference").is_object()) {
      const json& r = doc.at("reference");
      if (r.contains("moment_x") && r.contains("chord") && r.at("moment_x").is_number() && r.at("chord").is_number())
        m.notes.push_back("CM about x = " + g(r.at("moment_x").get<double>()) + " on the chord " +
                          g(r.at("chord").get<double>()) + " (case length unit), points in order of alpha");
    }
    set.files["cm_cl.svg"] = render_svg(m);

    // drag_polar.svg: CL against CD (with the edge model of the result) and
    // against the Trefftz-plane induced drag (attached flow).
    const bool have_drag =
        std::all_of(pts.begin(), pts.end(), [](const Pt& q) { return q.CD.has_value() && q.CDi_trefftz.has_value(); });
    if (have_drag) {
      Figure d;
      d.title = title_of(opt, "drag polar");
      d.columns = 2;
      struct DragQ {
        const char* id;
        const char* title;
        std::optional<double> Pt::*field;
      };
      const DragQ dq[] = {{"CL_CD", "CL vs CD (the result's edge model)", &Pt::CD},
                          {"CL_CDi_trefftz", "CL vs CDi_trefftz (attached flow)", &Pt::CDi_trefftz}};
      for (const DragQ& q : dq)
        d.panels.push_back(setting_panel(
            q.id, q.title, std::string(q.id).substr(3), "CL", [&](const Pt& t) { return *(t.*(q.field)); },
            [](const Pt& t) { return t.CL; }, all));
      d.notes.push_back("CD = C_N sin a - C_T cos a of the forces in CL (a sharp edge's suction turned into vortex "
                        "lift normal to the plate; a round edge's kept as thrust); CDi_trefftz: the Trefftz-plane "
                        "induced drag of the attached flow; points in order of alpha");
      set.files["drag_polar.svg"] = render_svg(d);

      // lift_to_drag.svg: L/D = CL/CD against alpha and against CL, at the
      // points with CL > 0 and CD > 0 (elsewhere L/D is no figure of merit).
      Figure ld;
      ld.title = title_of(opt, "lift-to-drag ratio");
      ld.columns = 2;
      const auto positive = [](const Pt& t) { return t.CL > 0.0 && *t.CD > 0.0; };
      const auto lod = [](const Pt& t) { return t.CL / *t.CD; };
      const std::size_t dropped = static_cast<std::size_t>(std::count_if(pts.begin(), pts.end(), [&](const Pt& t) { return !positive(t); }));
      ld.panels.push_back(setting_panel(
          "LD_alpha", "L/D = CL/CD vs alpha", "alpha (deg)", "L/D", [](const Pt& t) { return t.alpha; }, lod, positive));
      ld.panels.push_back(setting_panel(
          "LD_CL", "L/D = CL/CD vs CL", "CL", "L/D", [](const Pt& t) { return t.CL; }, lod, positive));
      ld.notes.push_back("CD as in drag_polar.svg (inviscid: no skin friction, so L/D is an upper bound)" +
                         (dropped ? "; " + std::to_string(dropped) + " point(s) with CL <= 0 or CD <= 0 left out"
                                  : std::string()));
      set.files["lift_to_drag.svg"] = render_svg(ld);
    } else {
      set.skipped.push_back("drag_polar.svg: the result has no CD (written before issue 23, or a lifting line)");
      set.skipped.push_back("lift_to_drag.svg: the result has no CD (written before issue 23, or a lifting line)");
    }
  } else {
    set.skipped.push_back("cl_alpha.svg: no flap/height setting has more than one alpha");
    set.skipped.push_back("cm_cl.svg: no flap/height setting has more than one alpha");
    set.skipped.push_back("drag_polar.svg: no flap/height setting has more than one alpha");
    set.skipped.push_back("lift_to_drag.svg: no flap/height setting has more than one alpha");
  }

  // ground_effect.svg
  const auto by_alpha = group_by<AlphaKey>(pts, alpha_of);
  {
    Figure f;
    f.title = title_of(opt, "ground effect");
    f.columns = 2;
    Panel pl, pm;
    pl.id = "dCL";
    pl.title = "Delta CL = CL(h/b) - CL(reference)";
    pl.x_label = "h/b";
    pl.y_label = "Delta CL";
    pm.id = "dCM";
    pm.title = "Delta CM = CM(h/b) - CM(reference)";
    pm.x_label = "h/b";
    pm.y_label = "Delta CM";
    std::vector<std::string> ge_alpha, ge_flaps, ge_refs;
    for (const auto& [key, idx] : by_alpha) {
      std::optional<std::size_t> ref;
      std::vector<std::size_t> ground;
      for (std::size_t i : idx) {
        if (!pts[i].hb) {
          if (!ref) ref = i;
        } else {
          ground.push_back(i);
        }
      }
      std::stable_sort(ground.begin(), ground.end(), [&](std::size_t a, std::size_t b) { return *pts[a].hb < *pts[b].hb; });
      std::string ref_text = "free air";
      if (!ref && ground.size() >= 2) {
        ref = ground.back();
        ref_text = "h/b = " + g(*pts[*ref].hb);
      }
      if (!ref || ground.empty()) continue;
      Series sl, sm;
      sl.id = sm.id = "a" + id_num(key.alpha) + flaps_id(key.flaps);
      sl.label = sm.label = "alpha = " + g(key.alpha) + " deg" + (key.flaps.empty() ? "" : ", " + flaps_label(key.flaps)) +
                            " (ref. " + ref_text + ")";
      for (std::size_t i : ground) {
        sl.x.push_back(*pts[i].hb);
        sl.y.push_back(pts[i].CL - pts[*ref].CL);
        sm.x.push_back(*pts[i].hb);
        sm.y.push_back(pts[i].CM - pts[*ref].CM);
      }
      pl.series.push_back(std::move(sl));
      pm.series.push_back(std::move(sm));
      ge_alpha.push_back("alpha = " + g(key.alpha) + " deg");
      ge_flaps.push_back(flaps_label(key.flaps));
      if (std::find(ge_refs.begin(), ge_refs.end(), ref_text) == ge_refs.end()) ge_refs.push_back(ref_text);
    }
    for (Panel* q : {&pl, &pm}) factor_legend(*q, q->series.size(), ge_alpha, "alpha", ge_flaps, kFlapName);
    if (pl.series.empty()) {
      set.skipped.push_back(
          "ground_effect.svg: no alpha/flap setting has an in-ground point and a reference (free air or a larger h/b)");
    } else {
      f.panels.push_back(std::move(pl));
      f.panels.push_back(std::move(pm));
      f.notes.push_back("reference: the free-air point of the same alpha and flaps, else the largest h/b of the sweep" +
                        std::string(ge_refs.size() == 1 ? " (here " + ge_refs.front() + " for every curve)" : ""));
      set.files["ground_effect.svg"] = render_svg(f);
    }
  }

  // control_derivatives.svg
  {
    std::size_t nflaps = 0;
    bool any = false, any_ground = false;
    for (const Pt& p : pts)
      if (!p.dCL_ddelta.empty()) {
        any = true;
        nflaps = std::max(nflaps, p.dCL_ddelta.size());
        if (p.hb) any_ground = true;
      }
    if (!any) {
      set.skipped.push_back("control_derivatives.svg: the result holds no flap derivatives ([derivatives] flaps = true)");
    } else if (!any_ground) {
      set.skipped.push_back("control_derivatives.svg: flap derivatives only in free air (no h/b to plot against)");
    } else {
      Figure f;
      f.title = title_of(opt, "control derivatives vs height");
      f.columns = 2;
      std::vector<std::string> free_notes;
      for (std::size_t fl = 0; fl < nflaps; ++fl) {
        const std::string which = nflaps > 1 ? " of flap #" + std::to_string(fl) : std::string();
        Panel pl, pm;
        pl.id = nflaps > 1 ? "dCL_ddelta_flap" + std::to_string(fl) : std::string("dCL_ddelta");
        pl.title = "dCL/ddelta" + which + " (per deg)";
        pl.x_label = "h/b";
        pl.y_label = "dCL/ddelta (1/deg)";
        pm.id = nflaps > 1 ? "dCM_ddelta_flap" + std::to_string(fl) : std::string("dCM_ddelta");
        pm.title = "dCM/ddelta" + which + " (per deg)";
        pm.x_label = "h/b";
        pm.y_label = "dCM/ddelta (1/deg)";
        std::vector<std::string> cd_alpha, cd_flaps;
        for (const auto& [key, idx] : by_alpha) {
          std::vector<std::size_t> ground;
          const std::string setting = "flap #" + std::to_string(fl) + ", alpha = " + g(key.alpha) + " deg" +
                                      (key.flaps.empty() ? "" : ", " + flaps_label(key.flaps));
          for (std::size_t i : idx) {
            if (pts[i].dCL_ddelta.size() <= fl) continue;
            if (pts[i].hb) ground.push_back(i);
            else
              free_notes.push_back("free air, " + setting + ": dCL/ddelta = " + g(pts[i].dCL_ddelta[fl]) +
                                   ", dCM/ddelta = " + g(pts[i].dCM_ddelta[fl]) + " per deg");
          }
          if (ground.empty()) continue;
          std::stable_sort(ground.begin(), ground.end(), [&](std::size_t a, std::size_t b) { return *pts[a].hb < *pts[b].hb; });
          Series sl, sm;
          sl.id = sm.id = "flap" + std::to_string(fl) + "_a" + id_num(key.alpha) + flaps_id(key.flaps);
          sl.label = sm.label = setting;
          for (std::size_t i : ground) {
            sl.x.push_back(*pts[i].hb);
            sl.y.push_back(pts[i].dCL_ddelta[fl]);
            sm.x.push_back(*pts[i].hb);
            sm.y.push_back(pts[i].dCM_ddelta[fl]);
          }
          pl.series.push_back(std::move(sl));
          pm.series.push_back(std::move(sm));
          cd_alpha.push_back("alpha = " + g(key.alpha) + " deg");
          cd_flaps.push_back(flaps_label(key.flaps));
        }
        if (pl.series.empty()) continue;
        for (Panel* q : {&pl, &pm}) factor_legend(*q, q->series.size(), cd_alpha, "alpha", cd_flaps, kFlapName);
        f.panels.push_back(std::move(pl));
        f.panels.push_back(std::move(pm));
      }
      f.notes.push_back("central differences of the result ([derivatives] flap_step_deg); flap #n = [[flaps]] entry n");
      for (const std::string& n : free_notes) f.notes.push_back(n);
      set.files["control_derivatives.svg"] = render_svg(f);
    }
  }
  return set;
}

std::vector<std::filesystem::path> write_plot_set(const PlotSet& set, const std::filesystem::path& dir) {
  io::require_writable_directory(dir);
  std::vector<std::filesystem::path> out;
  for (const auto& [name, text] : set.files) {
    io::write_file_atomic(dir / name, text);
    out.push_back(dir / name);
  }
  return out;
}

}  // namespace vlmfig::plot
