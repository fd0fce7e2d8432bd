// report/report.cpp - reports/accuracy.md and SVG plots (see report.hpp).
#include "vlmfig/report/report.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "vlmfig/io/fortran_runner.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/model.hpp"
#include "vlmfig/report/claims.hpp"
#include "vlmfig/report/dataset.hpp"
#include "vlmfig/report/sim.hpp"
#include "vlmfig/report/validation.hpp"
#if __has_include("vlmfig/variants.hpp")
#include "vlmfig/variants.hpp"
#define VLMFIG_HAVE_VARIANT_EFFECT_TABLE 1
#endif

namespace vlmfig::report {
namespace {

std::string fm(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  std::string s = b;
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);  // no "-0.000"
  return s;
}
std::string esc(std::string s) {  // markdown table cell
  std::string o;
  for (char c : s) {
    if (c == '|') o += "\\|";
    else if (c == '\n') o += ' ';
    else o += c;
  }
  return o;
}
std::string xml(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else o += c;
  }
  return o;
}

// ------------------------------------------------------------------ SVG
struct Curve {
  std::string name, color;
  bool dashed = false, markers = false, hollow = false;
  std::vector<std::pair<double, double>> pts;
};

std::string svg_plot(const std::string& title, const std::string& xl, const std::string& yl,
                     const std::vector<Curve>& curves) {
  double x0 = 0, x1 = 1, y0 = 0, y1 = 0.1;
  for (const auto& c : curves)
    for (const auto& [x, y] : c.pts) {
      x1 = std::max(x1, x);
      y1 = std::max(y1, y);
      y0 = std::min(y0, y);
    }
  x1 = std::ceil(x1 / 5.0) * 5.0;
  y1 = std::ceil(y1 * 5.0) / 5.0;
  const double W = 640, H = 420, L = 60, Rm = 180, T = 30, B = 50;
  auto X = [&](double x) { return L + (x - x0) / (x1 - x0) * (W - L - Rm); };
  auto Y = [&](double y) { return H - B - (y - y0) / (y1 - y0) * (H - T - B); };
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W
    << " " << H << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << L << "\" y=\"18\" font-size=\"13\">" << xml(title) << "</text>\n";
  for (double x = x0; x <= x1 + 1e-9; x += 5.0)
    s << "<line x1=\"" << fm("%.1f", X(x)) << "\" y1=\"" << fm("%.1f", Y(y0)) << "\" x2=\"" << fm("%.1f", X(x))
      << "\" y2=\"" << fm("%.1f", Y(y1)) << "\" stroke=\"#ddd\"/><text x=\"" << fm("%.1f", X(x)) << "\" y=\""
      << fm("%.1f", H - B + 15) << "\" text-anchor=\"middle\">" << fm("%g", x) << "</text>\n";
  for (double y = y0; y <= y1 + 1e-9; y += 0.2)
    s << "<line x1=\"" << L << "\" y1=\"" << fm("%.1f", Y(y)) << "\" x2=\"" << fm("%.1f", X(x1)) << "\" y2=\""
      << fm("%.1f", Y(y)) << "\" stroke=\"#ddd\"/><text x=\"" << L - 5 << "\" y=\"" << fm("%.1f", Y(y) + 4)
      << "\" text-anchor=\"end\">" << fm("%.1f", y) << "</text>\n";
  s << "<text x=\"" << fm("%.1f", (L + X(x1)) / 2) << "\" y=\"" << H - 12 << "\" text-anchor=\"middle\">" << xml(xl)
    << "</text>\n";
  s << "<text x=\"15\" y=\"" << fm("%.1f", (T + H - B) / 2) << "\" transform=\"rotate(-90 15 "
    << fm("%.1f", (T + H - B) / 2) << ")\" text-anchor=\"middle\">" << xml(yl) << "</text>\n";
  int row = 0;
  for (const auto& c : curves) {
    if (c.markers) {
      for (const auto& [x, y] : c.pts)
        s << "<circle cx=\"" << fm("%.1f", X(x)) << "\" cy=\"" << fm("%.1f", Y(y)) << "\" r=\"3.5\" fill=\""
          << (c.hollow ? "none" : c.color) << "\" stroke=\"" << c.color << "\"/>\n";
    } else if (!c.pts.empty()) {
      s << "<polyline fill=\"none\" stroke=\"" << c.color << "\" stroke-width=\"1.8\""
        << (c.dashed ? " stroke-dasharray=\"6 4\"" : "") << " points=\"";
      for (const auto& [x, y] : c.pts) s << fm("%.1f", X(x)) << "," << fm("%.1f", Y(y)) << " ";
      s << "\"/>\n";
    }
    const double ly = T + 10 + 16 * row++;
    const double lx = W - Rm + 10;
    if (c.markers)
      s << "<circle cx=\"" << lx + 10 << "\" cy=\"" << ly << "\" r=\"3.5\" fill=\"" << (c.hollow ? "none" : c.color)
        << "\" stroke=\"" << c.color << "\"/>";
    else
      s << "<line x1=\"" << lx << "\" y1=\"" << ly << "\" x2=\"" << lx + 20 << "\" y2=\"" << ly << "\" stroke=\""
        << c.color << "\" stroke-width=\"1.8\"" << (c.dashed ? " stroke-dasharray=\"6 4\"" : "") << "/>";
    s << "<text x=\"" << lx + 26 << "\" y=\"" << ly + 4 << "\">" << xml(c.name) << "</text>\n";
  }
  s << "</svg>\n";
  return s.str();
}

// ------------------------------------------------------------ cross-check
struct XRow {
  std::string name;
  std::map<std::string, double> rel;  // coefficient -> rel diff
  bool ok = false;
  std::string converged;
};

const std::vector<std::string> kCoeffs = {"CL_potential", "CL_vortex", "CL", "CM_potential",
                                          "CM_vortex",    "CM",        "Kp", "Kv"};

double coeff(const Loads& l, const std::string& k) {
  if (k == "CL_potential") return l.CL_potential;
  if (k == "CL_vortex") return l.CL_vortex;
  if (k == "CL") return l.CL;
  if (k == "CM_potential") return l.CM_potential;
  if (k == "CM_vortex") return l.CM_vortex;
  if (k == "CM") return l.CM;
  if (k == "Kp") return l.Kp;
  return l.Kv;
}

std::vector<XRow> crosscheck(const std::filesystem::path& cases_dir, const std::filesystem::path& exe, int threads) {
  std::vector<std::filesystem::path> files;
  if (std::filesystem::is_directory(cases_dir))
    for (const auto& e : std::filesystem::directory_iterator(cases_dir))
      if (e.path().extension() == ".toml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<XRow> rows(files.size());
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next++) < files.size();) {
      XRow& r = rows[i];
      r.name = files[i].stem().string();
      try {
        const Case c = io::read_case_file(files[i]);
        const Result m = analyze(c), f = io::run_fortran(c, exe);
        for (const auto& k : kCoeffs) {
          double worst = 0.0;
          for (std::size_t p = 0; p < m.points.size() && p < f.points.size(); ++p) {
            const double a = coeff(m.points[p].loads, k), b = coeff(f.points[p].loads, k);
            const double sc = std::max(std::fabs(a), std::fabs(b));
            worst = std::max(worst, sc > 0 ? std::fabs(a - b) / sc : 0.0);
          }
          r.rel[k] = worst;
        }
        r.converged = f.points.empty() ? "?" : f.points[0].wake.converged ? "yes" : "no";
        r.ok = m.points.size() == f.points.size();
      } catch (const std::exception&) {
        r.ok = false;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, threads); ++t) pool.emplace_back(work);
  for (auto& t : pool) t.join();
  return rows;
}

// ------------------------------------------------------------ effect tables
struct EffectCase {
  std::string name;
  Spec spec;
};
std::vector<EffectCase> effect_cases() {
  std::vector<EffectCase> v;
  Spec listed;
  listed.dihedral_deg = -0.1;
  listed.alpha_deg = {24};
  listed.heights = {0.1};
  listed.te_flap = true;
  listed.flap_deg = {8.5};
  v.push_back({"listed (24 deg, h/b 0.1, flap 8.5)", listed});
  Spec a10;
  a10.alpha_deg = {10};
  v.push_back({"free air 10 deg", a10});
  Spec a24;
  a24.alpha_deg = {24};
  v.push_back({"free air 24 deg", a24});
  Spec g;
  g.alpha_deg = {16};
  g.heights = {0.3};
  v.push_back({"h/b 0.3, 16 deg", g});
  return v;
}

std::string pct(double v, double base) {
  if (base == 0.0) return "n/a";
  return fm("%+.2f", 100.0 * (v / base - 1.0)) + " %";
}

void effect_table(std::ostringstream& md, Runner& runner, Engine base_engine, bool only_implemented) {
  const auto cases = effect_cases();
  md << "| switch (QUIRKS.md) | ";
  for (const auto& c : cases) md << esc(c.name) << ": CL / CM / Kv | ";
  md << "\n|---|";
  for (std::size_t i = 0; i < cases.size(); ++i) md << "---|";
  md << "\n| (baseline values) | ";
  for (const auto& c : cases) {
    const auto& o = runner.get(base_engine, c.spec)[0];
    md << (o.ok ? fm("%.4f", o.loads.CL) + " / " + fm("%.4f", o.loads.CM) + " / " + fm("%.3f", o.loads.Kv) : "failed")
       << " | ";
  }
  md << "\n";
  for (const auto& s : model_switches()) {
    md << "| `" << s.key << "` | ";
    if (only_implemented && !s.implemented_when_true) {
      for (std::size_t i = 0; i < cases.size(); ++i) md << "not implemented yet | ";
      md << "\n";
      continue;
    }
    for (const auto& c : cases) {
      Spec f = c.spec;
      f.flip_switches = {std::string(s.key)};
      const auto& b = runner.get(base_engine, c.spec)[0];
      const auto& o = runner.get(base_engine, f)[0];
      if (!o.ok || !b.ok)
        md << "failed | ";
      else
        md << pct(o.loads.CL, b.loads.CL) << " / " << pct(o.loads.CM, b.loads.CM) << " / " << pct(o.loads.Kv, b.loads.Kv)
           << " | ";
    }
    md << "\n";
  }
}

void run_effects(Runner& runner, std::ostringstream& md, bool ref) {
  md << "### Legacy variant with one correction switched on\n\n"
        "Change relative to the legacy variant (all quirks on) when one switch of `[model]` is set to its "
        "corrected value; 5 x 4 lattice, relaxed wake, 10 nodes x 0.2 c0.\n\n";
  effect_table(md, runner, Engine::legacy, true);
  md << "\n### Reference variant with one correction switched off\n\n";
  if (!ref) {
    md << "**Pending the reference variant.** `--variant reference` is not available in this build ("
       << esc(reference_unavailable_reason())
       << "). This table fills in by itself once it is: each row is the reference variant with one switch set back "
          "to the 1990 behaviour.\n";
    return;
  }
#ifdef VLMFIG_HAVE_VARIANT_EFFECT_TABLE
  md << "From `vlmfig::variant_effect_table()` (modern/include/vlmfig/variants.hpp), the table docs/variants.md "
        "embeds:\n\n"
     << variant_effect_table() << "\n";
  (void)runner;
#else
  md << "Change relative to the reference variant when one switch is set back to the 1990 behaviour.\n\n";
  effect_table(md, runner, Engine::reference, false);
#endif
}

std::string stat_cells(const Stats& s, const char* f) {
  if (s.n == 0) return "0 | - | - | - | - | -";
  return std::to_string(s.n) + " | " + fm(f, s.rms) + " | " + fm(f, s.max_abs) + " | " + fm("%+.4f", s.bias) + " | " +
         fm("%.3g", s.xmin) + " .. " + fm("%.3g", s.xmax) + " | " + std::to_string(s.within) + "/" + std::to_string(s.n);
}

}  // namespace

std::filesystem::path find_repository_root(const std::filesystem::path& start) {
  std::error_code ec;
  for (auto p = std::filesystem::weakly_canonical(start, ec); !p.empty(); p = p.parent_path()) {
    if (std::filesystem::is_directory(p / "validation_data") && std::filesystem::is_directory(p / "tests/golden/cases"))
      return p;
    if (p == p.parent_path()) break;
  }
  return {};
}

std::map<std::string, std::string> generate_report(const ReportOptions& opt) {
  const auto datasets = discover_datasets(opt.root / "validation_data");
  Runner runner(opt.legacy_exe, opt.threads);
  const bool ref = reference_available();

  // Pass 1: collect every run, then run them concurrently; pass 2: numbers.
  std::vector<DataSetComparison> comps;
  std::vector<ClaimResult> claims;
  const DataSet* claims_ds = nullptr;
  for (const auto& d : datasets)
    if (d.kind == "paper_claim") claims_ds = &d;
  for (int pass = 0; pass < 2; ++pass) {
    runner.set_collect(pass == 0);
    comps.clear();
    for (const auto& d : datasets) comps.push_back(compare_dataset(d, runner));
    if (claims_ds) claims = check_claims(*claims_ds, datasets, runner);
    std::ostringstream sink;
    run_effects(runner, sink, ref);
    if (pass == 0) runner.run_pending();
  }
  const auto xrows = crosscheck(opt.root / "tests/golden/cases", opt.legacy_exe, std::max(2, opt.threads));

  std::map<std::string, std::string> files;
  std::ostringstream md;
  md << "# Accuracy report\n\n"
        "<!-- Generated by `vlmfig report --out reports/` (CMake target `report`). Do not edit by hand: the "
        "validation test `ReportIsCurrent` fails when this file differs from what the command writes now. -->\n\n"
        "How far each solver is from each data set, how the modern legacy variant matches the Fortran port, and "
        "what the port says about each claim of NASA CR-185572. Engines: **port** = the Fortran port "
        "(`vlmfig-legacy`), **legacy** = modern solver, legacy variant (the 1990 numerics, quirks kept), "
        "**reference** = modern solver, reference variant (every correction of QUIRKS.md on).\n\n";
  md << "Reference variant: **" << (ref ? "available" : "not available in this build") << "**";
  if (!ref) md << " (" << esc(reference_unavailable_reason()) << "); its columns read \"not available\" and fill in when it lands";
  md << ".\n\n";

  // ---------------- summary
  md << "## 1. Summary: error against each data set\n\n"
        "Error = engine - data, over the rows that are compared (excluded rows dropped, `report_separately` rows "
        "counted in their own column). \"within\" = points inside the per-point tolerance (section 2 gives how it "
        "is built). Peer-program rows mix quantities, so their per-quantity groups are in section 2.\n\n"
        "| data set | kind | engine | set-up | points | RMS | max abs | bias | range | within tol | reported separately: points, RMS |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : comps) {
    if (!c.not_compared.empty()) {
      md << "| " << c.ds->id << " | " << c.ds->kind << " | - | - | not compared: " << esc(c.not_compared)
         << " | | | | | | |\n";
      continue;
    }
    for (const auto& r : c.runs) {
      md << "| " << c.ds->id << " | " << c.ds->kind << " | " << engine_name(r.engine) << " | " << esc(r.setup) << " | ";
      if (!r.available) {
        md << esc(r.note) << " | | | | | | |\n";
        continue;
      }
      std::vector<const ComparedPoint*> main, sep;
      for (const auto& p : r.points) (p.separate ? sep : main).push_back(&p);
      const Stats s = stats(main), t = stats(sep);
      const char* f = c.ds->kind == "experiment" ? "%.4f" : "%.4g";
      md << stat_cells(s, f) << " | " << t.n << (t.n ? ", " + fm(f, t.rms) : std::string()) << " |\n";
    }
  }

  // ---------------- per data set
  md << "\n## 2. Data sets in detail\n\n"
        "Found by globbing `validation_data/*/dataset.toml`; a new folder appears here without a code change (a "
        "data set with no comparison defined for its kind is listed as discovered only).\n\n";
  int sec = 0;
  for (const auto& c : comps) {
    const DataSet& ds = *c.ds;
    md << "### 2." << ++sec << " `" << ds.id << "` (" << ds.kind << ")\n\n" << esc(ds.title) << ".\n\n";
    md << "- Source: " << esc(ds.source) << "\n";
    if (!ds.trust.empty()) md << "- Trust: " << ds.trust << " (" << esc(ds.trust_reason) << ")\n";
    md << "- Rows: " << c.rows << "; excluded: " << c.excluded << "; reported separately: " << c.separate << "\n";
    for (std::size_t i = 0; i < ds.exclude.size(); ++i)
      md << "  - exclude #" << i + 1 << " (`" << esc(describe(ds.exclude[i].when)) << "`): dropped "
         << (i < c.excluded_by_rule.size() ? c.excluded_by_rule[i] : 0) << " rows - " << esc(ds.exclude[i].reason) << "\n";
    for (std::size_t i = 0; i < ds.report_separately.size(); ++i)
      md << "  - report_separately #" << i + 1 << " (`" << esc(describe(ds.report_separately[i].when)) << "`, "
         << ds.report_separately[i].basis << "): " << (i < c.separate_by_rule.size() ? c.separate_by_rule[i] : 0)
         << " rows - " << esc(ds.report_separately[i].reason) << "\n";
    if (!c.not_compared.empty()) {
      md << "- Not compared: " << esc(c.not_compared) << ".\n\n";
      continue;
    }
    md << "- Method: " << esc(c.method) << ".\n- Tolerance: " << esc(c.tolerance) << ".\n\n";
    for (const auto& r : c.runs) {
      md << "**" << engine_name(r.engine) << "**, " << esc(r.setup) << ": ";
      if (!r.available) {
        md << esc(r.note) << ".\n\n";
        continue;
      }
      if (!r.note.empty()) md << esc(r.note) << ".";
      md << "\n\n| group | points | RMS | max abs | bias | " << c.x_name
         << " range | within tol | max rel | separately: points, RMS, max abs |\n|---|---|---|---|---|---|---|---|---|\n";
      std::vector<std::string> groups;
      for (const auto& p : r.points)
        if (std::find(groups.begin(), groups.end(), p.group) == groups.end()) groups.push_back(p.group);
      for (const auto& g : groups) {
        std::vector<const ComparedPoint*> main, sep;
        for (const auto& p : r.points)
          if (p.group == g) (p.separate ? sep : main).push_back(&p);
        const Stats s = stats(main), t = stats(sep);
        md << "| " << esc(g) << " | " << stat_cells(s, "%.4g") << " | " << (s.n ? fm("%.2f", 100 * s.max_rel) + " %" : "-")
           << " | " << t.n << (t.n ? ", " + fm("%.4g", t.rms) + ", " + fm("%.4g", t.max_abs) : std::string()) << " |\n";
      }
      md << "\n";
    }
    // Plots for CL(alpha) experiments: one per aspect ratio.
    if (ds.kind == "experiment" && !c.runs.empty()) {
      std::set<std::string> As;
      for (const auto& r : c.runs)
        for (const auto& p : r.points) As.insert(p.label.substr(0, p.label.find(' ')));
      for (const auto& A : As) {
        std::vector<Curve> curves;
        const std::vector<std::string> colors = {"#1f77b4", "#2ca02c", "#9467bd", "#8c564b"};
        std::map<std::string, int> gi;
        for (const auto& p : c.runs[1].points) {
          if (p.label.rfind(A + " ", 0) != 0) continue;
          const std::string key = p.group + (p.separate ? " (separate)" : "");
          if (!gi.count(key)) {
            gi[key] = static_cast<int>(curves.size());
            Curve cv;
            cv.name = "data " + key;
            cv.color = colors[curves.size() % colors.size()];
            cv.markers = true;
            cv.hollow = p.separate;
            curves.push_back(cv);
          }
          curves[gi[key]].pts.emplace_back(p.x, p.data);
        }
        const std::vector<std::string> ecol = {"#d62728", "#ff7f0e", "#17becf"};
        int k = 0;
        for (const auto& r : c.runs) {
          ++k;
          if (!r.available || r.engine == Engine::port) continue;
          Curve cv;
          cv.name = engine_name(r.engine) + (r.setup.rfind("10 x 9", 0) == 0 ? " 10x9" : " 5x4");
          cv.color = r.engine == Engine::legacy ? ecol[0] : ecol[1];
          cv.dashed = r.setup.rfind("10 x 9", 0) == 0;
          std::map<double, double> byx;
          for (const auto& p : r.points)
            if (p.label.rfind(A + " ", 0) == 0 && p.ok) byx[p.x] = p.model;
          cv.pts.assign(byx.begin(), byx.end());
          curves.push_back(cv);
        }
        const std::string name = ds.id + "_" + A.substr(2) + ".svg";
        files[name] = svg_plot(ds.id + ": CL vs alpha, " + A, "alpha (deg)", "CL", curves);
        md << "![" << ds.id << " " << A << "](" << name << ")\n\n";
      }
    }
  }

  // ---------------- cross-check
  md << "## 3. Cross-check: legacy variant vs Fortran port\n\n"
        "The case matrix of `tests/crosscheck` (copied to `tests/golden/cases/`), each case run by the modern "
        "legacy variant and by the port through the namelist `io::write_namelist` writes. Contract: 1e-9 relative.\n\n"
        "| coefficient | max relative difference over " << xrows.size() << " cases | worst case |\n|---|---|---|\n";
  bool xok = true;
  for (const auto& r : xrows) xok = xok && r.ok;
  for (const auto& k : kCoeffs) {
    double w = 0.0;
    std::string wn = "-";
    for (const auto& r : xrows)
      if (r.ok && r.rel.at(k) > w) {
        w = r.rel.at(k);
        wn = r.name;
      }
    md << "| " << k << " | " << (w < 1e-15 ? std::string("< 1e-15") : (w < 1e-12 ? std::string("< 1e-12") : fm("%.1e", w)))
       << " | " << (w < 1e-12 ? std::string("-") : wn) << " |\n";
  }
  md << "\nAll cases ran in both engines: " << (xok ? "yes" : "NO") << ". Differences are round-off (LU "
        "factorisation and summation order); they are shown as bounds (< 1e-12) so that the report does not "
        "depend on the machine's last bits.\n\n";

  // ---------------- claims
  std::map<std::string, int> counts;
  for (const auto& c : claims) ++counts[verdict_name(c.verdict)];
  md << "## 4. Paper claims (NASA CR-185572 Part II)\n\n"
        "Each claim of `validation_data/paper_claims/claims.toml` with its verdict. reproduced / not reproduced is "
        "decided on the port and the legacy variant (both must pass; they agree to 1e-9 on every number, asserted "
        "by the validation test). The wing of most figures and every lattice are not stated in the report: the "
        "checks presume the DATA.FOR 70 deg delta (dihedral -0.1 deg) on the PANEL.FOR 5 x 4 lattice, 10 wake "
        "nodes x 0.2 c0, unless the claim names another wing. \"not checked here\" = a convention or equation the "
        "harness does not recompute (the reason is given).\n\n";
  md << "Verdicts: ";
  bool first = true;
  for (const auto& v : {Verdict::reproduced, Verdict::not_reproduced, Verdict::not_checkable, Verdict::not_checked}) {
    md << (first ? "" : ", ") << "**" << verdict_name(v) << "** " << counts[verdict_name(v)];
    first = false;
  }
  md << " (of " << claims.size() << ").\n\n";
  md << "| claim | page | fig. | paper's value | port | legacy variant | reference variant | verdict | explanation |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : claims) {
    auto val = [&](int k) {
      const auto& e = c.engines[k];
      if (!e.computed) return e.text.empty() ? std::string("-") : e.text;
      return e.text + (k == 2 ? (e.pass ? " (passes)" : " (fails)") : "");
    };
    md << "| " << c.id << " | " << c.page << " | " << esc(c.figure) << " | " << esc(c.paper_value) << " | "
       << esc(val(0)) << " | " << esc(val(1)) << " | " << esc(val(2)) << " | **" << verdict_name(c.verdict) << "** | "
       << esc(c.explanation) << " |\n";
  }

  // ---------------- effects
  md << "\n## 5. Effect of each quirk\n\n";
  run_effects(runner, md, ref);

  md << "\n## 6. Regression references\n\n"
        "`tests/golden/` holds the legacy variant's JSON result of every case of the matrix above. They are "
        "regression references, not validation: they say the numbers did not change, not that they are right. "
        "`vlmfig diff OLD.json NEW.json` compares two results field by field; `tests/golden/regenerate.sh "
        "\"reason\"` rewrites the references and records why in `tests/golden/CHANGELOG.md`.\n";
  files["accuracy.md"] = md.str();
  return files;
}

std::map<std::string, std::string> write_report(const ReportOptions& opt, const std::filesystem::path& out_dir) {
  auto files = generate_report(opt);
  std::filesystem::create_directories(out_dir);
  for (const auto& [name, text] : files) {
    std::ofstream o(out_dir / name, std::ios::binary);
    if (!o) throw std::runtime_error("cannot write " + (out_dir / name).string());
    o << text;
  }
  return files;
}

}  // namespace vlmfig::report
