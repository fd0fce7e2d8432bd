// report/report.cpp - reports/accuracy.md and SVG plots (see report.hpp).
#include "vlmfig/report/report.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <optional>
#include <set>
#include <sstream>
#include <thread>
#include <toml++/toml.h>

#include "vlmfig/io/fortran_runner.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/model.hpp"
#include "vlmfig/converge.hpp"
#include "vlmfig/report/budget.hpp"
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

// One series' polyline through pts (mapped by X, Y), and its legend entry at
// (lx, ly): a marker or a line sample of the given width, then the name.
template <class FX, class FY>
void svg_polyline(std::ostream& s, const std::vector<std::pair<double, double>>& pts, const std::string& color,
                  bool dashed, FX X, FY Y) {
  s << "<polyline fill=\"none\" stroke=\"" << color << "\" stroke-width=\"1.8\""
    << (dashed ? " stroke-dasharray=\"6 4\"" : "") << " points=\"";
  for (const auto& [x, y] : pts) s << fm("%.1f", X(x)) << "," << fm("%.1f", Y(y)) << " ";
  s << "\"/>\n";
}
void svg_legend_entry(std::ostream& s, double lx, double ly, const std::string& name, const std::string& color,
                      bool markers, bool hollow, bool dashed, double width) {
  if (markers)
    s << "<circle cx=\"" << lx + 10 << "\" cy=\"" << ly << "\" r=\"3.5\" fill=\"" << (hollow ? "none" : color)
      << "\" stroke=\"" << color << "\"/>";
  else
    s << "<line x1=\"" << lx << "\" y1=\"" << ly << "\" x2=\"" << lx + 20 << "\" y2=\"" << ly << "\" stroke=\""
      << color << "\" stroke-width=\"" << width << "\"" << (dashed ? " stroke-dasharray=\"6 4\"" : "") << "/>";
  s << "<text x=\"" << lx + 26 << "\" y=\"" << ly + 4 << "\">" << xml(name) << "</text>\n";
}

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
      svg_polyline(s, c.pts, c.color, c.dashed, X, Y);
    }
    svg_legend_entry(s, W - Rm + 10, T + 10 + 16 * row++, c.name, c.color, c.markers, c.hollow, c.dashed, 1.8);
  }
  s << "</svg>\n";
  return s.str();
}

// General x-y plot with automatic "nice" ticks, optional log axes and bars.
struct Axes {
  bool logx = false, logy = false;
  std::optional<double> ymin, ymax;
};
struct Series {
  std::string name, color;
  bool dashed = false, markers = false, hollow = false, bars = false;
  std::vector<std::pair<double, double>> pts;
};

double nice_step(double range) {
  const double raw = range / 6.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * mag >= raw) return m * mag;
  return 10.0 * mag;
}

std::string svg_xy(const std::string& title, const std::string& xl, const std::string& yl,
                   const std::vector<Series>& series, const Axes& ax = {},
                   const std::vector<std::pair<double, std::string>>& xlabels = {}) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const auto& c : series)
    for (const auto& [x, y] : c.pts) {
      if ((ax.logx && x <= 0) || (ax.logy && y <= 0)) continue;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  if (x0 > x1) x0 = 0, x1 = 1;
  if (y0 > y1) y0 = 0, y1 = 1;
  if (ax.ymin) y0 = *ax.ymin;
  if (ax.ymax) y1 = *ax.ymax;
  auto tx = [&](double v) { return ax.logx ? std::log10(v) : v; };
  auto ty = [&](double v) { return ax.logy ? std::log10(v) : v; };
  double X0 = tx(x0), X1 = tx(x1), Y0 = ty(y0), Y1 = ty(y1);
  std::vector<double> xt, yt;
  auto ticks = [](double& a, double& b, bool log, std::vector<double>& t) {
    if (b - a < 1e-12) {
      a -= 0.5;
      b += 0.5;
    }
    if (log) {
      a = std::floor(a);
      b = std::ceil(b);
      for (double v = a; v <= b + 1e-9; v += 1.0) t.push_back(v);
    } else {
      const double st = nice_step(b - a);
      a = std::floor(a / st + 1e-9) * st;
      b = std::ceil(b / st - 1e-9) * st;
      for (double v = a; v <= b + st * 1e-6; v += st) t.push_back(v);
    }
  };
  ticks(X0, X1, ax.logx, xt);
  ticks(Y0, Y1, ax.logy, yt);
  const double B = xlabels.empty() ? 50.0 : 170.0, W = 660, H = 370 + B, L = 70, Rm = 220, T = 30;
  auto X = [&](double x) { return L + (tx(x) - X0) / (X1 - X0) * (W - L - Rm); };
  auto Y = [&](double y) { return H - B - (ty(y) - Y0) / (Y1 - Y0) * (H - T - B); };
  auto PX = [&](double t) { return L + (t - X0) / (X1 - X0) * (W - L - Rm); };
  auto PY = [&](double t) { return H - B - (t - Y0) / (Y1 - Y0) * (H - T - B); };
  auto label = [](double t, bool log) { return log ? "1e" + fm("%.0f", t) : fm("%g", std::fabs(t) < 1e-12 ? 0.0 : t); };
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W
    << " " << H << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << L << "\" y=\"18\" font-size=\"13\">" << xml(title) << "</text>\n";
  if (xlabels.empty())
    for (double t : xt)
      s << "<line x1=\"" << fm("%.1f", PX(t)) << "\" y1=\"" << fm("%.1f", PY(Y0)) << "\" x2=\"" << fm("%.1f", PX(t))
        << "\" y2=\"" << fm("%.1f", PY(Y1)) << "\" stroke=\"#ddd\"/><text x=\"" << fm("%.1f", PX(t)) << "\" y=\""
        << fm("%.1f", H - B + 15) << "\" text-anchor=\"middle\">" << label(t, ax.logx) << "</text>\n";
  else
    for (const auto& [x, name] : xlabels)
      s << "<text x=\"" << fm("%.1f", X(x)) << "\" y=\"" << fm("%.1f", H - B + 8) << "\" font-size=\"8\" transform=\"rotate(40 "
        << fm("%.1f", X(x)) << " " << fm("%.1f", H - B + 8) << ")\">" << xml(name) << "</text>\n";
  for (double t : yt)
    s << "<line x1=\"" << L << "\" y1=\"" << fm("%.1f", PY(t)) << "\" x2=\"" << fm("%.1f", PX(X1)) << "\" y2=\""
      << fm("%.1f", PY(t)) << "\" stroke=\"#ddd\"/><text x=\"" << L - 5 << "\" y=\"" << fm("%.1f", PY(t) + 4)
      << "\" text-anchor=\"end\">" << label(t, ax.logy) << "</text>\n";
  s << "<text x=\"" << fm("%.1f", (L + PX(X1)) / 2) << "\" y=\"" << H - (xlabels.empty() ? 12 : 2)
    << "\" text-anchor=\"middle\">" << xml(xl) << "</text>\n";
  s << "<text x=\"15\" y=\"" << fm("%.1f", (T + H - B) / 2) << "\" transform=\"rotate(-90 15 "
    << fm("%.1f", (T + H - B) / 2) << ")\" text-anchor=\"middle\">" << xml(yl) << "</text>\n";
  int row = 0;
  for (const auto& c : series) {
    std::vector<std::pair<double, double>> pts;
    for (const auto& [x, y] : c.pts)
      if (!(ax.logx && x <= 0) && !(ax.logy && y <= 0)) pts.emplace_back(x, y);
    if (c.bars) {
      for (const auto& [x, y] : pts)
        s << "<rect x=\"" << fm("%.1f", X(x) - 3) << "\" y=\"" << fm("%.1f", Y(y)) << "\" width=\"6\" height=\""
          << fm("%.1f", std::max(0.0, PY(Y0) - Y(y))) << "\" fill=\"" << c.color << "\"/>\n";
    } else if (c.markers) {
      for (const auto& [x, y] : pts)
        s << "<circle cx=\"" << fm("%.1f", X(x)) << "\" cy=\"" << fm("%.1f", Y(y)) << "\" r=\"3.5\" fill=\""
          << (c.hollow ? "none" : c.color) << "\" stroke=\"" << c.color << "\"/>\n";
    } else if (!pts.empty()) {
      svg_polyline(s, pts, c.color, c.dashed, X, Y);
    }
    svg_legend_entry(s, W - Rm + 10, T + 10 + 16 * row++, c.name, c.color, c.markers, c.hollow, c.dashed,
                     c.bars ? 6.0 : 1.8);
  }
  s << "</svg>\n";
  return s.str();
}

// ------------------------------------------------------------ cross-check
// A long line, cut at spaces into lines of at most `width` characters
// (markdown joins them again); `indent` starts every line after the first.
std::string wrap_text(const std::string& text, std::size_t width, const std::string& indent) {
  std::string out, line;
  std::istringstream words(text);
  for (std::string w; words >> w;) {
    if (!line.empty() && line.size() + 1 + w.size() > width) {
      out += line + "\n";
      line = indent;
    }
    line += (line.empty() || line == indent ? "" : " ") + w;
  }
  return out + line;
}

// The report as a reviewer reads it (issue 24): no line over 1000
// characters. A table row that would be longer moves its long cells (over
// 160 characters) into numbered notes under the table ("note 3" in the
// cell), and every long line of prose or of a note is wrapped at 100.
std::string readable_markdown(const std::string& md) {
  constexpr std::size_t kMaxLine = 1000, kLongCell = 160, kWrap = 100;
  std::istringstream in(md);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::ostringstream out;
  int note = 0;
  bool fence = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string& l = lines[i];
    if (l.rfind("```", 0) == 0) fence = !fence;
    if (fence || l.size() <= kMaxLine) {
      out << l << "\n";
      continue;
    }
    if (l.rfind("|", 0) != 0) {
      out << wrap_text(l, kWrap, "") << "\n";
      continue;
    }
    // A table: rewrite its long rows, then list the notes after its last row.
    std::vector<std::string> notes;
    std::size_t j = i;
    for (; j < lines.size() && lines[j].rfind("|", 0) == 0; ++j) {
      const std::string& row = lines[j];
      if (row.size() <= kMaxLine) {
        out << row << "\n";
        continue;
      }
      std::string rewritten = "|";
      std::size_t start = 1;
      while (start < row.size()) {
        std::size_t bar = row.find(" | ", start);
        const bool last = bar == std::string::npos;
        std::string cell = last ? row.substr(start) : row.substr(start, bar + 1 - start);
        if (last && !cell.empty() && cell.back() == '|') cell.pop_back();
        std::string trimmed = cell;
        while (!trimmed.empty() && trimmed.front() == ' ') trimmed.erase(trimmed.begin());
        while (!trimmed.empty() && trimmed.back() == ' ') trimmed.pop_back();
        if (trimmed.size() > kLongCell) {
          notes.push_back(std::to_string(++note) + ". " + trimmed);
          trimmed = "note " + std::to_string(note);
        }
        rewritten += " " + trimmed + " |";
        if (last) break;
        start = bar + 2;
      }
      out << rewritten << "\n";
    }
    if (!notes.empty()) {
      out << "\nNotes to the table above:\n\n";
      for (const auto& n : notes) out << wrap_text(n, kWrap, "   ") << "\n";
    }
    i = j - 1;
  }
  return out.str();
}

// The lattice part of a set-up text ("10 x 9 (the port's largest lattice), 10
// wake nodes ..." -> "10 x 9"): the at-a-glance line names only that.
std::string setup_lattice(const std::string& setup) {
  const auto cut = setup.find_first_of("(,;");
  std::string s = setup.substr(0, cut);
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s.empty() ? setup : s;
}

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
        "corrected value; 5 x 4 lattice, relaxed wake, 10 nodes x 0.2 c0 (0.1 c0 for the reference).\n\n";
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

// ------------------------------------------------------------ extra plots
// Runs behind the plots that span data sets. Called once in collect mode
// (md == nullptr: only the Specs are recorded) and once to render.
const std::vector<double> kPlotAspects = {0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 4.0};
const std::vector<double> kPlotHeights = {0.1, 0.2, 0.3, 0.5, 1.0};
const std::vector<std::pair<int, int>> kConvergenceLattices = {{2, 4}, {4, 8}, {8, 16}, {16, 32}};

Spec flat_delta(double aspect, int nc, int ns, double alpha) {
  Spec s;
  s.le_sweep_deg = delta_sweep_deg(aspect);
  s.chordwise = nc;
  s.spanwise = ns;
  s.wake = WakeModel::flat;
  s.alpha_deg = {alpha};
  return s;
}

const char* engine_color(Engine e) { return e == Engine::port ? "#7f7f7f" : e == Engine::legacy ? "#d62728" : "#ff7f0e"; }

void extra_plots(Runner& runner, const std::vector<DataSetComparison>& comps, const std::vector<XRow>& xrows,
                 std::map<std::string, std::string>* files, std::ostringstream* md) {
  const bool render = md != nullptr;
  const std::vector<Engine> variants = {Engine::legacy, Engine::reference};
  auto usable = [&](Engine e) { return runner.available(e); };
  if (render)
    *md << "## 3. Plots across data sets\n\n"
           "Generated with the numbers above (`vlmfig report`); the runs behind them are listed under each plot.\n\n";

  // (a) AVL ground-effect ratio vs h/b.
  for (double alpha : {10.0, 20.0}) {
    Spec oge;
    oge.le_sweep_deg = 70.0;
    oge.wake = WakeModel::flat;
    oge.alpha_deg = {alpha};
    Spec ge = oge;
    ge.heights = kPlotHeights;
    std::vector<Series> ser;
    const std::string tag = "alpha " + fm("%g", alpha);
    for (const auto& c : comps) {
      if (c.ds->id != "avl_3p40_delta70") continue;
      for (const std::string model : {"T", "P"}) {
        const std::string g = "CL(h/b)/CL(free air), model " + model + ", alpha " + fm("%g", alpha);
        Series d;
        d.name = "AVL model " + model + (model == "P" ? " (separate)" : "");
        d.color = model == "T" ? "#1f77b4" : "#2ca02c";
        d.markers = true;
        d.hollow = model == "P";
        for (const auto& r : c.runs) {
          if (!r.available) continue;
          for (const auto& p : r.points)
            if (p.group == g) {
              if (std::find_if(d.pts.begin(), d.pts.end(), [&](const auto& q) { return q.first == p.x; }) == d.pts.end())
                d.pts.emplace_back(p.x, p.data);
            }
        }
        std::sort(d.pts.begin(), d.pts.end());
        if (!d.pts.empty()) ser.push_back(d);
      }
      for (const auto& r : c.runs) {
        if (!r.available || r.engine == Engine::port) continue;
        Series m;
        m.name = engine_name(r.engine) + " 20x20 cos";
        m.color = engine_color(r.engine);
        for (const auto& p : r.points)
          if (p.group == "CL(h/b)/CL(free air), model T, alpha " + fm("%g", alpha) && p.ok) m.pts.emplace_back(p.x, p.model);
        std::sort(m.pts.begin(), m.pts.end());
        if (!m.pts.empty()) ser.push_back(m);
      }
    }
    for (Engine e : {Engine::port, Engine::legacy, Engine::reference}) {
      if (!usable(e)) continue;
      const auto& f = runner.get(e, oge);
      const auto& g = runner.get(e, ge);
      Series m;
      m.name = engine_name(e) + " 5x4";
      m.color = engine_color(e);
      m.dashed = true;
      for (std::size_t i = 0; i < g.size() && i < kPlotHeights.size(); ++i)
        if (g[i].ok && f[0].ok) m.pts.emplace_back(kPlotHeights[i], g[i].loads.CL_potential / f[0].loads.CL_potential);
      ser.push_back(m);
    }
    if (render) {
      const std::string name = "avl_ground_ratio_alpha" + fm("%g", alpha) + ".svg";
      (*files)[name] = svg_xy("70 deg delta: CLp(h/b) / CLp(free air), " + tag + " (flat wake)", "h/b (root TE height / span)",
                              "ratio to free air", ser);
      *md << "![AVL ground-effect ratio, " << tag << "](" << name << ")\n\n";
    }
  }
  if (render)
    *md << "AVL data: `validation_data/avl_3p40_delta70` (model T = level ground, the closer model; model P is "
           "reported separately). Engines: flat wake in the chord plane, 10 nodes x 0.2 c0 (0.1 c0 for the reference); solid lines on AVL's "
           "20 x 20 cosine lattice (the port cannot run it), dashed on the PANEL.FOR 5 x 4 lattice for all three "
           "engines.\n\n";

  // (b) Kp and Kv vs aspect ratio.
  std::map<Engine, std::vector<std::pair<double, double>>> kp, kv;
  for (Engine e : variants) {
    if (!usable(e)) continue;
    for (double A : kPlotAspects) {
      const auto& o = runner.get(e, flat_delta(A, 10, 20, 10.0));
      if (o[0].ok) {
        kp[e].emplace_back(A, o[0].loads.Kp);
        kv[e].emplace_back(A, o[0].loads.Kv);
      }
    }
  }
  if (render) {
    std::vector<Series> sp, sv;
    Series slp{"slender pi A / 2 (Jones)", "#000000", true, false, false, false, {}};
    for (double A : kPlotAspects)
      if (A <= 2.0) slp.pts.emplace_back(A, std::numbers::pi * A / 2.0);
    Series slv{"slender limit Kv = pi", "#000000", true, false, false, false,
               {{kPlotAspects.front(), std::numbers::pi}, {kPlotAspects.back(), std::numbers::pi}}};
    sp.push_back(slp);
    sv.push_back(slv);
    for (const auto& c : comps) {
      if (c.ds->id != "vlmsa_vlmpc_delta") continue;
      std::map<std::string, Series> p1, p2;
      for (const auto& row : c.ds->rows) {
        const auto A = number(row, "A");
        const auto k1 = number(row, "Kp_per_rad"), k2 = number(row, "Kv_le");
        const std::string lat = cell(row, "lattice");
        if (!A || !k1 || !k2) continue;
        for (auto* m : {&p1, &p2}) {
          auto& se = (*m)[lat];
          se.name = "VLM-SA " + lat;
          se.markers = true;
          se.hollow = lat.find("10x20") == std::string::npos;
          se.color = "#1f77b4";
        }
        p1[lat].pts.emplace_back(*A, *k1);
        p2[lat].pts.emplace_back(*A, *k2);
      }
      for (auto& [k, se] : p1) sp.push_back(se);
      for (auto& [k, se] : p2) sv.push_back(se);
    }
    for (Engine e : variants) {
      if (!kp.count(e)) continue;
      sp.push_back({engine_name(e) + " 10x20", engine_color(e), false, false, false, false, kp[e]});
      sv.push_back({engine_name(e) + " 10x20", engine_color(e), false, false, false, false, kv[e]});
    }
    (*files)["kp_vs_aspect_ratio.svg"] =
        svg_xy("Pointed deltas: potential-lift factor Kp vs A (flat wake, alpha 10)", "aspect ratio A", "Kp (per rad)", sp);
    (*files)["kv_vs_aspect_ratio.svg"] = svg_xy("Pointed deltas: vortex-lift factor Kv vs A (flat wake, alpha 10)",
                                                "aspect ratio A", "Kv", sv, Axes{false, false, 0.0, std::nullopt});
    *md << "![Kp vs A](kp_vs_aspect_ratio.svg)\n\n![Kv vs A](kv_vs_aspect_ratio.svg)\n\n"
           "Pointed deltas (tan sweep = 4/A), 10 x 20 uniform lattice (VLM-SA's), flat wake 10 nodes x 0.2 c0 (0.1 c0 for the reference), alpha "
           "10 deg. VLM-SA: `validation_data/vlmsa_vlmpc_delta` (hollow: its 20 x 50 build). Slender-wing limits "
           "(A -> 0): Kp -> pi A / 2 (drawn for A <= 2), Kv -> pi.\n\n";
  }

  // (c) Lattice convergence of Kp and Kv.
  std::vector<Series> conv;
  std::ostringstream tab;
  tab << "| engine | quantity | " ;
  for (auto [nc, ns] : kConvergenceLattices) tab << nc << " x " << ns << " | ";
  tab << "extrapolated | observed order |\n|---|---|";
  for (std::size_t i = 0; i < kConvergenceLattices.size() + 2; ++i) tab << "---|";
  tab << "\n";
  int colour = 0;
  for (Engine e : variants) {
    if (!usable(e)) continue;
    std::vector<double> fkp, fkv, n;
    for (auto [nc, ns] : kConvergenceLattices) {
      const auto& o = runner.get(e, flat_delta(1.0, nc, ns, 10.0));
      fkp.push_back(o[0].loads.Kp);
      fkv.push_back(o[0].loads.Kv);
      n.push_back(static_cast<double>(nc * ns));
    }
    if (!render) continue;
    for (int q = 0; q < 2; ++q) {
      const auto& f = q == 0 ? fkp : fkv;
      const std::size_t k = f.size();
      const double d1 = f[k - 3] - f[k - 2], d2 = f[k - 2] - f[k - 1];
      const bool mono = d1 * d2 > 0 && std::fabs(d2) < std::fabs(d1);
      const double p = mono ? std::log2(d1 / d2) : 0.0;
      const double finf = mono ? f[k - 1] + (f[k - 1] - f[k - 2]) / (std::pow(2.0, p) - 1.0) : f[k - 1];
      Series se;
      se.name = engine_name(e) + (q == 0 ? " Kp" : " Kv") + (mono ? ", p = " + fm("%.2f", p) : ", not monotone");
      se.color = std::vector<std::string>{"#d62728", "#9467bd", "#ff7f0e", "#8c564b"}[colour++ % 4];
      se.dashed = q == 1;
      for (std::size_t i = 0; i + (mono ? 0 : 1) < k; ++i) {
        const double err = std::fabs(f[i] - finf) / std::fabs(finf);
        if (err > 0) se.pts.emplace_back(n[i], err);
      }
      conv.push_back(se);
      tab << "| " << engine_name(e) << " | " << (q == 0 ? "Kp" : "Kv") << " | ";
      for (double v : f) tab << fm("%.5f", v) << " | ";
      tab << (mono ? fm("%.5f", finf) : std::string("-")) << " | "
          << (mono ? fm("%.2f", p) + " per halving of h (" + fm("%.2f", p / 2.0) + " per doubling of N)" : std::string("not monotone"))
          << " |\n";
    }
  }
  if (render) {
    (*files)["lattice_convergence.svg"] = svg_xy("Delta A = 1: relative error vs panels (half wing), flat wake, alpha 10",
                                                 "panels per half wing N", "|f - f_extrapolated| / f", conv,
                                                 Axes{true, true, std::nullopt, std::nullopt});
    *md << "![lattice convergence](lattice_convergence.svg)\n\n"
           "Pointed delta A = 1, uniform lattices refined by 2 in both directions, flat wake 10 nodes x 0.2 c0 (0.1 c0 for the reference), "
           "alpha 10 deg. Error against the Richardson extrapolation from the three finest lattices (its observed "
           "order p per halving of the panel size; the slope on the plot is p / 2 per doubling of N); the finest "
           "lattice's point is the extrapolation's own error estimate.\n\n"
        << tab.str() << "\n";
  }

  // (d) Cross-check: max relative difference per case.
  if (render) {
    Series b;
    b.name = "max over coefficients (decade bound)";
    b.color = "#1f77b4";
    b.bars = true;
    std::vector<std::pair<double, std::string>> names;
    double worst = 0.0;
    for (std::size_t i = 0; i < xrows.size(); ++i) {
      double w = 0.0;
      for (const auto& [k, v] : xrows[i].rel) w = std::max(w, v);
      worst = std::max(worst, w);
      // Decade bound, at least 1e-12: below that the difference is round-off
      // whose last bits depend on the machine, build and summation order
      // (observed 2e-16 to 8e-14), and a finer bound would make the plot
      // differ between two regenerations of the report.
      const double bound = w > 1e-12 ? std::pow(10.0, std::ceil(std::log10(w))) : 1e-12;
      b.pts.emplace_back(static_cast<double>(i + 1), xrows[i].ok ? bound : 1.0);
      names.emplace_back(static_cast<double>(i + 1), xrows[i].name);
    }
    Series contract{"contract 1e-9", "#d62728", true, false, false, false,
                    {{0.5, 1e-9}, {static_cast<double>(xrows.size()) + 0.5, 1e-9}}};
    (*files)["crosscheck_max_rel_diff.svg"] =
        svg_xy("Legacy variant vs Fortran port: max relative difference per case", "", "max |rel diff| (bound)",
               {b, contract}, Axes{false, true, 1e-17, 1e-8}, names);
    *md << "![cross-check per case](crosscheck_max_rel_diff.svg)\n\n"
           "Each bar: the largest relative difference over the coefficients of section 4's table, rounded up to its "
           "decade and at least 1e-12, the round-off floor (a failed case is drawn at 1).\n\n";
  }
}

// A row's own discretisation error (validation.hpp RowDiscretisation).
std::string row_disc_text(const ComparedPoint& p, Engine e) {
  if (!p.disc) return "none (no lattice: planform geometry)";
  const RowDiscretisation& d = *p.disc;
  if (!d.error_abs) return "not computed";
  std::string v;
  for (std::size_t i = 0; i < d.values.size() && i < d.lattices.size(); ++i)
    v += (i ? ", " : "") + std::to_string(d.lattices[i].chordwise) + "x" + std::to_string(d.lattices[i].spanwise) +
         " " + fm("%.5g", d.values[i]);
  return fm("%.2g", *d.error_abs) + " (" + v + "; " + d.scheme + (e == Engine::port ? "; legacy variant's lattices" : "") +
         ")";
}

// Largest relative row error of a run and where, the median, the count.
std::string row_disc_summary(const EngineRun& r) {
  std::vector<double> rel;
  double worst = -1.0;
  std::string where;
  int missing = 0;
  for (const auto& p : r.points) {
    if (!p.ok || !p.disc) continue;
    if (!p.disc->error_abs || p.model == 0.0) {
      ++missing;
      continue;
    }
    const double e = *p.disc->error_abs / std::fabs(p.model);
    rel.push_back(e);
    if (e > worst) {
      worst = e;
      where = p.label;
    }
  }
  if (rel.empty()) return "per row: none computed";
  std::sort(rel.begin(), rel.end());
  return "per row (section 2, " + std::to_string(rel.size()) + " rows" +
         (missing ? ", " + std::to_string(missing) + " not computed" : std::string()) + "): median " +
         fm("%.2g", 100.0 * rel[rel.size() / 2]) + " %, largest " + fm("%.2g", 100.0 * worst) + " % (" + where + ")";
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
  Runner runner(opt.legacy_exe, opt.threads);
  return generate_report(opt, runner);
}

std::map<std::string, std::string> generate_report(const ReportOptions& opt, Runner& runner) {
  const auto datasets = discover_datasets(opt.root / "validation_data");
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
    for (const auto& d : datasets) comps.push_back(compare_dataset(d, runner, datasets));
    if (claims_ds) claims = check_claims(*claims_ds, datasets, runner);
    std::ostringstream sink;
    run_effects(runner, sink, ref);
    if (pass == 0) {
      extra_plots(runner, comps, {}, nullptr, nullptr);
      runner.run_pending();
    }
  }
  const auto xrows = crosscheck(opt.root / "tests/golden/cases", opt.legacy_exe, std::max(2, opt.threads));
  // The verdict against the contract (1e-9 relative), with the cases that
  // break it named: not "round-off" when the check fails.
  constexpr double kContract = 1e-9;  // issue 3's contract, tests/crosscheck
  std::vector<std::string> beyond, not_run;
  double worst_all = 0.0;
  for (const auto& r : xrows) {
    if (!r.ok) {
      not_run.push_back(r.name);
      continue;
    }
    double w = 0.0;
    for (const auto& k : kCoeffs) w = std::max(w, r.rel.at(k));
    worst_all = std::max(worst_all, w);
    if (w > kContract) beyond.push_back(r.name + " (" + fm("%.1e", w) + ")");
  }
  auto join_names = [](const std::vector<std::string>& v) {
    std::string out;
    for (const auto& n : v) out += (out.empty() ? "" : ", ") + n;
    return out;
  };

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

  // ---------------- at a glance (README.md's Status quotes this block)
  md << "## At a glance\n\n"
        "One line per data set: the verdict of the engine it is judged on (the reference variant, on its last "
        "set-up: the finest lattice; the legacy variant where the reference does not run), that set-up, the "
        "largest miss (engine - data beyond the point's tolerance) and the other engines' verdicts. Detail: "
        "section 1 (every engine and set-up), section 2 (every point outside its tolerance, with its reason).\n\n"
     << kGlanceBegin << "\n"
     << "| data set | verdict | judged on | largest miss | other engines |\n|---|---|---|---|---|\n";
  for (const auto& c : comps) {
    if (!c.not_compared.empty()) continue;  // paper claims: section 5
    const EngineRun* judged = nullptr;
    for (const auto& r : c.runs)
      if (r.available && !r.points.empty() && r.engine == Engine::reference) judged = &r;
    if (!judged)
      for (const auto& r : c.runs)
        if (r.available && !r.points.empty() && r.engine == Engine::legacy) judged = &r;
    if (!judged) continue;
    const ComparedPoint* worst = nullptr;
    int misses = 0, compared = 0;
    for (const auto& p : judged->points) {
      if (!p.ok || p.separate) continue;
      ++compared;
      if (!p.miss()) continue;
      ++misses;
      if (!worst || std::fabs(p.model - p.data) - p.tol > std::fabs(worst->model - worst->data) - worst->tol)
        worst = &p;
    }
    std::string miss = "none (" + std::to_string(compared) + " points within tolerance)";
    if (worst)
      miss = std::to_string(misses) + " of " + std::to_string(compared) + "; largest " + esc(worst->label) + " (" +
             esc(worst->group) + "): " + fm("%.4g", worst->model) + " vs data " + fm("%.4g", worst->data) +
             ", tol " + fm("%.2g", worst->tol);
    std::string others;
    for (const auto& r : c.runs) {
      if (&r == judged || !r.available || r.points.empty()) continue;
      others += (others.empty() ? "" : "; ") + engine_name(r.engine) + " " + (r.pass ? "pass" : "fail") + " (" +
                setup_lattice(r.setup) + ")";
    }
    md << "| " << c.ds->id << " | **" << (judged->pass ? "pass" : "fail") << "** | " << engine_name(judged->engine)
       << ", " << esc(judged->setup) << " | " << miss << " | " << (others.empty() ? "-" : others) << " |\n";
  }
  md << "| cross-check: legacy variant vs Fortran port | **" << (beyond.empty() && not_run.empty() ? "pass" : "fail")
     << "** | " << xrows.size() << " cases of tests/golden/cases, contract 1e-9 relative | "
     << (beyond.empty() ? "none (largest " + (worst_all < 1e-12 ? std::string("< 1e-12") : fm("%.1e", worst_all)) + ")"
                        : std::to_string(beyond.size()) + " cases beyond the contract (section 4)")
     << " | - |\n"
     << kGlanceEnd << "\n\n";

  // ---------------- summary
  md << "## 1. Summary: how far each engine is from each data set\n\n"
        "One line per data set, engine and set-up. Error = engine - data over the compared rows (excluded rows "
        "dropped; `report_separately` rows, e.g. points past vortex breakdown, are in the last column, never "
        "silently dropped). **Verdict**: experiments pass when, per aspect ratio, the RMS is at most the RMS of "
        "the suction-analogy formula with VLM-SA's Kp and Kv on the same points + the engine's own discretisation "
        "error (RMS of Roache's two-lattice GCI of CL at those points; the baseline's own line is given); peer programs and closed forms pass when every "
        "compared point is inside its per-point tolerance (section 2 gives how each tolerance is built and lists "
        "every point outside it with the reason).\n\n"
        "| data set | engine | set-up | points | RMS | max abs | within tol | verdict | reported separately: points, RMS |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : comps) {
    if (!c.not_compared.empty()) {
      md << "| " << c.ds->id << " (" << c.ds->kind << ") | - | - | | | | | not compared: " << esc(c.not_compared)
         << " | |\n";
      continue;
    }
    const char* f = c.ds->kind == "experiment" ? "%.4f" : "%.4g";
    bool baseline_done = false;
    for (const auto& r : c.runs) {
      std::vector<const ComparedPoint*> main, sep;
      for (const auto& p : r.points) (p.separate ? sep : main).push_back(&p);
      if (!c.baseline_name.empty() && !baseline_done && r.available) {
        // The method baseline on the same points (independent of the lattice).
        std::vector<ComparedPoint> bp, bs;
        for (const auto* p : main)
          if (p->baseline) {
            bp.push_back(*p);
            bp.back().model = *p->baseline;
          }
        for (const auto* p : sep)
          if (p->baseline) {
            bs.push_back(*p);
            bs.back().model = *p->baseline;
          }
        std::vector<const ComparedPoint*> bpp, bsp;
        for (const auto& p : bp) bpp.push_back(&p);
        for (const auto& p : bs) bsp.push_back(&p);
        const Stats s = stats(bpp), t = stats(bsp);
        md << "| " << c.ds->id << " | *baseline*: VLM-SA suction analogy | " << esc(c.baseline_name) << " | " << s.n
           << " | " << fm(f, s.rms) << " | " << fm(f, s.max_abs) << " | " << s.within << "/" << s.n
           << " | (reference for the verdicts below) | " << t.n << (t.n ? ", " + fm(f, t.rms) : std::string()) << " |\n";
        baseline_done = true;
      }
      md << "| " << c.ds->id << " | " << engine_name(r.engine) << " | " << esc(r.setup) << " | ";
      if (!r.available) {
        md << " | | | | " << esc(r.note) << " | |\n";
        continue;
      }
      const Stats s = stats(main), t = stats(sep);
      md << s.n << " | " << (s.n ? fm(f, s.rms) : "-") << " | " << (s.n ? fm(f, s.max_abs) : "-") << " | " << s.within
         << "/" << s.n << " | " << r.verdict << " | " << t.n << (t.n ? ", " + fm(f, t.rms) : std::string()) << " |\n";
    }
  }
  md << "\n";

  // ---------------- uncertainty budget
  md << "### 1.1 Uncertainty budget and development use\n\n"
        "Per data set and engine run: the lattice it ran on; the data uncertainty as the data set's `[uncertainty]` "
        "states it; the discretisation error of that lattice from a lattice-convergence study (`vlmfig converge`, "
        "modern/include/vlmfig/converge.hpp) of one representative point: Fs |f - f_ext| / |f| with the Richardson "
        "limit f_ext of four similar lattices (factors 1, 2, 3, 4 of the run's lattice; 1, 1.5, 2, 2.5 or 0.5 to "
        "1.25 for large ones) and Fs = "
     << fm("%.2f", kSafetyFactorThree)
     << " (Roache's two-lattice estimate with Fs = " << fm("%.1f", kSafetyFactorTwo)
     << " where the sequence has no limit), with the study's verdict (it tests the asymptotic range, which three "
        "lattices cannot); every row's own discretisation error (summarised here, listed row by row in section 2): "
        "the row's quantity at its own alpha, h/b and flap, computed exactly as compared, on a triple of similar "
        "lattices: below "
     << kRowTripleFinerBelow
     << " panels (n, 2n, 3n), the run's lattice the coarsest, error Fs |f - f_ext|; from "
     << kRowTripleFinerBelow
     << " panels (n/2, 3n/4, n) rounded, the run's lattice the finest, error Roache's GCI_fine (Fs "
     << fm("%.2f", kSafetyFactorThree)
     << ", Celik's observed order); a triple without a limit (oscillating or diverging), or whose observed order "
        "is outside "
     << fm("%.1f", kRowOrderMin) << ".." << fm("%.1f", kRowOrderMax)
     << " (Eca and Hoekstra's range for the Fs 1.25 estimate: a lower p makes r^p - 1 small and the estimate "
        "unbounded), gets Roache's two-lattice "
        "estimate of the run's lattice and its neighbour (Fs "
     << fm("%.1f", kSafetyFactorTwo)
     << ", first order assumed); the wake residual of the representative point; and whether "
        "the data set informed a modelling choice (`[development]` in its dataset.toml: *used in development* is "
        "not independent evidence for the choice it informed; *held out* is).\n\n"
        "| data set | engine | set-up | lattice | data uncertainty | discretisation: quantity, point, error on this "
        "lattice (study) | wake | used in development (what it informed) / held out |\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : comps) {
    if (!c.not_compared.empty()) {
      md << "| " << c.ds->id << " | - | - | - | - | not compared | - | " << esc(development_text(*c.ds)) << " |\n";
      continue;
    }
    for (const auto& r : c.runs) {
      if (!r.available) continue;
      const Budget b = budget_of(c, r, runner);
      const auto& d = b.discretisation;
      md << "| " << c.ds->id << " | " << engine_name(r.engine) << " | " << esc(r.setup) << " | " << esc(b.lattice)
         << " | " << esc(b.data_uncertainty) << " | "
         << (d.computed ? esc(d.quantity + ", " + d.where + ": " + d.note + "; lattices " + d.lattices) : esc(d.note))
         << "; " << esc(row_disc_summary(r))
         << " | " << esc(b.wake.empty() ? std::string("-") : b.wake) << " | " << esc(development_text(*c.ds)) << " |\n";
    }
  }
  md << "\n";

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
    md << "- Development: " << esc(development_text(ds))
       << (ds.development_source.empty() ? std::string() : " (source: " + esc(ds.development_source) + ")") << "\n";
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
    md << "- Method: " << esc(c.method) << ".\n- Tolerance: " << esc(c.tolerance) << ".\n- Verdict: "
       << esc(c.verdict_rule) << ".\n\n";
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
      std::vector<const ComparedPoint*> miss;
      for (const auto& p : r.points)
        if (p.miss()) miss.push_back(&p);
      const auto checks = baseline_checks(r);
      if (!checks.empty()) {
        md << "Against the baseline (" << esc(c.baseline_name) << "), compared points only: ";
        bool first_check = true;
        for (const auto& k : checks) {
          md << (first_check ? "" : "; ") << k.group << ": " << k.n << " points, RMS " << fm("%.4f", k.rms)
             << " vs baseline " << fm("%.4f", k.baseline_rms) << " + GCI " << fm("%.4f", k.margin) << " -> "
             << (k.pass ? "pass" : "fail");
          first_check = false;
        }
        md << ".\n\n";
      }
      if (miss.empty()) {
        md << "Points outside the per-point tolerance: none.\n\n";
      } else {
        md << "Points outside the per-point tolerance (" << miss.size() << "):\n\n"
           << "| point | group | data | model | error | tol | why |\n|---|---|---|---|---|---|---|\n";
        for (const auto* p : miss)
          md << "| " << esc(p->label) << " | " << esc(p->group) << " | " << fm("%.4f", p->data) << " | "
             << fm("%.4f", p->model) << " | " << fm("%+.4f", p->model - p->data) << " | " << fm("%.4f", p->tol)
             << " | " << esc(p->reason) << " |\n";
        md << "\n";
      }
      md << "Every row with its own budget (data uncertainty as the source states it, part of tol; the "
            "discretisation error of this row's value on the run's lattice from the row's own lattice triple, "
            "section 1.1; the wake state of its run):\n\n"
            "| row | data | data unc. | model | error | tol | discretisation error on the run's lattice (triple: "
            "values; estimate) | wake |\n|---|---|---|---|---|---|---|---|\n";
      for (const auto& p : r.points) {
        if (!p.ok) continue;
        md << "| " << esc(p.label) << (p.separate ? " (separately)" : "") << " | " << fm("%.5g", p.data) << " | "
           << fm("%.2g", p.data_unc) << " | " << fm("%.5g", p.model) << " | " << fm("%+.3g", p.model - p.data)
           << " | " << fm("%.3g", p.tol) << " | " << esc(row_disc_text(p, r.engine)) << " | "
           << esc(p.wake.empty() ? std::string("-") : p.wake) << " |\n";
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
        {
          // The method baseline (suction analogy with VLM-SA's Kp, Kv).
          Curve b;
          b.name = "VLM-SA Kp, Kv formula";
          b.color = "#000000";
          b.dashed = true;
          std::map<double, double> byx;
          for (const auto& p : c.runs[1].points)
            if (p.label.rfind(A + " ", 0) == 0 && p.baseline) byx[p.x] = *p.baseline;
          b.pts.assign(byx.begin(), byx.end());
          if (!b.pts.empty()) curves.push_back(b);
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

  extra_plots(runner, comps, xrows, &files, &md);

  // ---------------- cross-check
  md << "## 4. Cross-check: legacy variant vs Fortran port\n\n"
        "The case matrix of `tests/crosscheck` (copied to `tests/golden/cases/`), each case run by the modern "
        "legacy variant and by the port through the namelist `io::write_namelist` writes. Contract: 1e-9 relative.\n\n"
        "| coefficient | max relative difference over " << xrows.size() << " cases | worst case |\n|---|---|---|\n";
  for (const auto& k : kCoeffs) {
    double w = 0.0;
    std::string wn = "-";
    for (const auto& r : xrows)
      if (r.ok && r.rel.at(k) > w) {
        w = r.rel.at(k);
        wn = r.name;
      }
    md << "| " << k << " | " << (w < 1e-12 ? std::string("< 1e-12") : fm("%.1e", w))  // round-off: one bin
       << " | " << (w < 1e-12 ? std::string("-") : wn) << " |\n";
  }
  if (beyond.empty() && not_run.empty())
    md << "\n**Verdict: PASS** - all " << xrows.size() << " cases ran in both engines and agree within the 1e-9 "
       << "contract (largest " << (worst_all < 1e-12 ? std::string("< 1e-12") : fm("%.1e", worst_all))
       << "). Differences below 1e-12 are round-off (LU factorisation and summation order) and are shown as that "
          "bound, so that the report does not depend on the machine's last bits.\n\n";
  else
    md << "\n**Verdict: FAIL** - " << beyond.size() << " of " << xrows.size()
       << " cases differ beyond the 1e-9 contract" << (beyond.empty() ? "" : ": " + join_names(beyond))
       << (not_run.empty() ? std::string() : "; not run in both engines: " + join_names(not_run))
       << ". `ctest --test-dir build -L crosscheck` names the coefficient of each.\n\n";

  // ---------------- claims
  std::map<std::string, int> counts;
  for (const auto& c : claims) ++counts[verdict_name(c.verdict)];
  md << "## 5. Paper claims (NASA CR-185572 Part II)\n\n"
        "Each claim of `validation_data/paper_claims/claims.toml` with its verdict. reproduced / not reproduced is "
        "decided on the port and the legacy variant (both must pass; they agree to 1e-9 on every number, asserted "
        "by the validation test). The wing of most figures and every lattice are not stated in the report: the "
        "checks presume the DATA.FOR 70 deg delta (dihedral -0.1 deg) on the PANEL.FOR 5 x 4 lattice, 10 wake "
        "nodes x 0.2 c0 (the reference variant: its own 0.1 c0), unless the claim names another wing. \"not checked here\" = a convention or equation the "
        "harness does not recompute (the reason is given).\n\n";
  md << "Verdicts: ";
  bool first = true;
  for (const auto& v : {Verdict::reproduced, Verdict::not_reproduced, Verdict::not_checkable, Verdict::not_checked,
                        Verdict::by_construction}) {
    md << (first ? "" : ", ") << "**" << verdict_name(v) << "** " << counts[verdict_name(v)];
    first = false;
  }
  md << " (of " << claims.size() << ").\n\n";
  // The reference variant's own verdict, and the claims it reverses.
  auto ref_verdict = [](const ClaimResult& c) -> std::string {
    const auto& e = c.engines[2];
    if (!e.computed) return "-";
    return e.pass ? "reproduced" : "not reproduced";
  };
  std::map<std::string, std::string> evidence, right;
  if (claims_ds) {
    const auto f = claims_ds->dir / "reference_reversals.toml";
    if (std::filesystem::exists(f)) {
      const toml::table t = toml::parse_file(f.string());
      if (const auto* arr = t["reversal"].as_array())
        for (const auto& n : *arr)
          if (const auto* r = n.as_table())
          {
            const std::string id = (*r)["id"].value_or(std::string());
            evidence[id] = (*r)["evidence"].value_or(std::string());
            right[id] = (*r)["right"].value_or(std::string());
          }
    }
  }
  int ref_computed = 0, ref_fail = 0;
  std::vector<const ClaimResult*> reversed;
  for (const auto& c : claims) {
    if (!c.engines[2].computed) continue;
    ++ref_computed;
    ref_fail += c.engines[2].pass ? 0 : 1;
    const bool port_ok = c.verdict == Verdict::reproduced, port_no = c.verdict == Verdict::not_reproduced;
    if ((port_ok && !c.engines[2].pass) || (port_no && c.engines[2].pass)) reversed.push_back(&c);
  }
  md << "Reference variant (its own verdict, same checks): **" << ref_computed - ref_fail << " of " << ref_computed
     << "** computed checks reproduced, " << ref_fail << " not reproduced; it reverses the port's verdict on **"
     << reversed.size() << "** claims (listed after the table).\n\n";
  md << "| claim | page | fig. | paper's value | port | legacy variant | reference variant | verdict (port, legacy) | "
        "reference verdict | explanation |\n"
        "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& c : claims) {
    auto val = [&](int k) {
      const auto& e = c.engines[k];
      if (!e.computed) return e.text.empty() ? std::string("-") : e.text;
      return e.text;
    };
    md << "| " << c.id << " | " << c.page << " | " << esc(c.figure) << " | " << esc(c.paper_value) << " | "
       << esc(val(0)) << " | " << esc(val(1)) << " | " << esc(val(2)) << " | **" << verdict_name(c.verdict) << "** | "
       << ref_verdict(c) << " | " << esc(c.explanation) << " |\n";
  }
  md << "\n### 5.1 Claims the reference variant reverses\n\n"
        "A claim the port reproduces and the reference does not (or the reverse). Which is right is decided by "
        "evidence outside the two engines: the 1990 quirk behind the difference, a peer program, a closed form "
        "(`validation_data/paper_claims/reference_reversals.toml`, one `[[reversal]]` with `id` and `evidence` per "
        "claim; \"not recorded\" until someone has examined it; `right` says which engine the evidence supports: port, "
        "reference, both (the claim describes the 1990 model, which the reference replaces) or undecided, with "
        "why). Every number quoted there is a data value of validation_data/, a number of this report or of "
        "docs/variants.md, or a measurement whose command is given.\n\n";
  if (reversed.empty()) {
    md << "None.\n";
  } else {
    md << "| claim | quantity | paper's value | port | reference variant | direction | which is right | evidence |\n"
          "|---|---|---|---|---|---|---|---|\n";
    for (const auto* c : reversed) {
      const auto it = evidence.find(c->id);
      md << "| " << c->id << " | " << esc(c->quantity) << " | " << esc(c->paper_value) << " | " << esc(c->engines[0].text)
         << " | " << esc(c->engines[2].text) << " | "
         << (c->verdict == Verdict::reproduced ? "reproduced by the port, not by the reference"
                                               : "not reproduced by the port, reproduced by the reference")
         << " | " << (right.count(c->id) && !right.at(c->id).empty() ? esc(right.at(c->id)) : std::string("not recorded"))
         << " | " << (it == evidence.end() || it->second.empty() ? std::string("not recorded") : esc(it->second))
         << " |\n";
    }
  }

  // ---------------- effects
  md << "\n## 6. Effect of each quirk\n\n";
  run_effects(runner, md, ref);

  md << "\n## 7. Regression references\n\n"
        "`tests/golden/` holds the legacy variant's JSON result of every case of the matrix above. They are "
        "regression references, not validation: they say the numbers did not change, not that they are right. "
        "`vlmfig diff OLD.json NEW.json` compares two results field by field; `tests/golden/regenerate.sh "
        "\"reason\"` rewrites the references and records why in `tests/golden/CHANGELOG.md`.\n";

  // ---------------- derivatives against AVL
  md << "\n## 8. Derivatives against AVL (reference variant)\n\n"
        "dCL/dalpha and dCM/dalpha at alpha = 0 (analyze()'s [derivatives], central differences of +-0.5 deg) "
        "against AVL 3.40's slope and its CM(apex) rows; the control derivatives against AVL's +8.5 deg flap "
        "increments per degree, on AVL's flap (full span, hinge at 88 % of the local chord), in and out of ground "
        "effect. Both on 20 x 20 cosine lattices, flat wake. AVL has no vortex lift, so the flap derivatives are of "
        "the potential part (divided by cos alpha: AVL's CL is the near-field force ~ Kp sin a cos a). The "
        "tolerance is built from the sources named in each row (AVL's printing, AVL's own discretisation error, "
        "ours from the lattice study, AVL's flap linearisation, and for the flap rows the wake model: AVL's model P "
        "(free-air rows) sheds its legs along the body axis, a flat wake in the chord plane, while the reference's "
        "flat wake runs along the free stream (QUIRKS.md Q4, `flat_wake_along_freestream`); the term is our own "
        "value recomputed with AVL's wake minus our value, on 20 x 20, a computed model-form term, not a widened "
        "allowance; AVL's model T (h/b 0.1 rows) and ours both shed along the free stream, term 0); nothing is "
        "fitted. A miss is reported as a miss.\n\n"
        "| quantity | condition | AVL (per deg) | AVL origin | reference (per deg) | difference | tol | tol built from | "
        "verdict |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& d : datasets)
    if (d.id == "avl_3p40_delta70")
      for (const auto& k : avl_derivative_checks(d)) {
        md << "| " << esc(k.quantity) << " | " << esc(k.condition) << " | " << fm("%.5f", k.avl) << " | "
           << esc(k.avl_origin) << " | " << (k.computed ? fm("%.5f", k.model) : "-") << " | "
           << (k.computed ? fm("%+.5f", k.model - k.avl) : "-") << " | " << (k.computed ? fm("%.5f", k.tol) : "-")
           << " | " << esc(k.computed ? k.tol_text : k.note) << " | "
           << (k.computed ? (k.pass ? "**pass**" : "**miss**") : "not computed") << " |\n";
      }

  // ---------------- lattice convergence of the study cases
  md << "\n## 9. Lattice convergence (`vlmfig converge`)\n\n"
        "Every case of `tests/validation/convergence/*.toml` on the lattices its `# lattices:` line names "
        "(coefficients on each lattice, Richardson limit, observed order p, Roache's GCI of the finest lattice "
        "with Fs = " << fm("%.2f", kSafetyFactorThree) << ", and the asymptotic-range verdict: with four lattices "
        "|GCI_32 / (r21^p GCI_21) - 1| <= " << fm("%.2f", kAsymptoticBand) << " with p of the coarser triple; "
        "modern/include/vlmfig/converge.hpp).\n\n";
  {
    std::vector<std::filesystem::path> cases;
    const auto dir = opt.root / "tests/validation/convergence";
    if (std::filesystem::is_directory(dir))
      for (const auto& e : std::filesystem::directory_iterator(dir))
        if (e.path().extension() == ".toml") cases.push_back(e.path());
    std::sort(cases.begin(), cases.end());
    for (const auto& f : cases) {
      std::ifstream in(f);
      std::string line, lat;
      while (std::getline(in, line))
        if (line.rfind("# lattices:", 0) == 0) lat = line.substr(11);
      try {
        const Case cs = io::read_case_file(f);
        const ConvergenceStudy st = converge(cs, parse_lattice_list(lat));
        md << "### `" << f.filename().string() << "`: " << esc(cs.title) << "\n\n```\n"
           << write_convergence_table(st) << "```\n\n";
      } catch (const std::exception& e) {
        md << "### `" << f.filename().string() << "`\n\nstudy failed: " << esc(e.what()) << "\n\n";
      }
    }
  }
  files["accuracy.md"] = readable_markdown(md.str());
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
