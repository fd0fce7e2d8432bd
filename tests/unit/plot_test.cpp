// SVG plots of a sweep (plot/svg.hpp, plot/sweep_plots.hpp, vlmfig plot,
// vlmfig run --plot). The results plotted here are written by the test
// itself (closed-form values), so every expected number is known without
// the code under test.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "test_util.hpp"
#include "vlmfig/analysis.hpp"
#include "vlmfig/io/toml_reader.hpp"
#include "vlmfig/io/vtk.hpp"
#include "vlmfig/plot/svg.hpp"
#include "vlmfig/plot/sweep_plots.hpp"
#include "../support/scratch.hpp"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// ---------------------------------------------------------------- XML check
// A strict, small well-formedness checker for the XML subset SVG and VTK
// files use: prolog, comments, elements, quoted attributes (unique per
// element), character data with the five predefined entities and numeric
// references. Returns "" when well-formed, else the first problem.
std::string xml_problem(const std::string& s) {
  std::size_t i = 0;
  std::vector<std::string> stack;
  bool root_seen = false;
  auto name_char = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.' || c == ':'; };
  auto check_text = [&](std::size_t a, std::size_t b) -> std::string {
    for (std::size_t k = a; k < b; ++k) {
      if (s[k] == '<') return "stray '<' at " + std::to_string(k);
      if (s[k] == '&') {
        const std::size_t e = s.find(';', k);
        if (e == std::string::npos || e > b) return "unterminated entity at " + std::to_string(k);
        const std::string ent = s.substr(k + 1, e - k - 1);
        static const std::set<std::string> ok = {"lt", "gt", "amp", "quot", "apos"};
        if (!ok.count(ent) && !(ent.size() > 1 && ent[0] == '#')) return "unknown entity &" + ent + ";";
        k = e;
      }
    }
    return "";
  };
  if (s.compare(0, 5, "<?xml") == 0) {
    i = s.find("?>");
    if (i == std::string::npos) return "unterminated prolog";
    i += 2;
  }
  while (i < s.size()) {
    const std::size_t lt = s.find('<', i);
    const std::size_t text_end = lt == std::string::npos ? s.size() : lt;
    if (const std::string p = check_text(i, text_end); !p.empty()) return p;
    if (stack.empty())
      for (std::size_t k = i; k < text_end; ++k)
        if (!std::isspace(static_cast<unsigned char>(s[k]))) return "text outside the root element";
    if (lt == std::string::npos) break;
    if (s.compare(lt, 4, "<!--") == 0) {
      const std::size_t e = s.find("-->", lt + 4);
      if (e == std::string::npos) return "unterminated comment";
      if (s.substr(lt + 4, e - lt - 4).find("--") != std::string::npos) return "'--' inside a comment";
      i = e + 3;
      continue;
    }
    const bool closing = s[lt + 1] == '/';
    std::size_t k = lt + (closing ? 2 : 1);
    const std::size_t n0 = k;
    while (k < s.size() && name_char(s[k])) ++k;
    const std::string name = s.substr(n0, k - n0);
    if (name.empty()) return "empty tag name at " + std::to_string(lt);
    if (closing) {
      while (k < s.size() && std::isspace(static_cast<unsigned char>(s[k]))) ++k;
      if (k >= s.size() || s[k] != '>') return "bad closing tag " + name;
      if (stack.empty() || stack.back() != name) return "mismatched </" + name + ">";
      stack.pop_back();
      i = k + 1;
      continue;
    }
    if (stack.empty() && root_seen) return "second root element <" + name + ">";
    std::set<std::string> attrs;
    for (;;) {
      const std::size_t ws = k;
      while (k < s.size() && std::isspace(static_cast<unsigned char>(s[k]))) ++k;
      if (k >= s.size()) return "unterminated tag <" + name + ">";
      if (s[k] == '>' || (s[k] == '/' && k + 1 < s.size() && s[k + 1] == '>')) break;
      if (k == ws) return "no space before an attribute in <" + name + ">";
      const std::size_t a0 = k;
      while (k < s.size() && name_char(s[k])) ++k;
      const std::string an = s.substr(a0, k - a0);
      if (an.empty() || k >= s.size() || s[k] != '=') return "bad attribute in <" + name + ">";
      if (!attrs.insert(an).second) return "duplicate attribute " + an + " in <" + name + ">";
      ++k;
      if (k >= s.size() || (s[k] != '"' && s[k] != '\'')) return "unquoted attribute " + an;
      const char q = s[k];
      const std::size_t e = s.find(q, k + 1);
      if (e == std::string::npos) return "unterminated attribute " + an;
      if (const std::string p = check_text(k + 1, e); !p.empty()) return p + " in attribute " + an;
      k = e + 1;
    }
    root_seen = true;
    if (s[k] == '/') {
      i = k + 2;
    } else {
      stack.push_back(name);
      i = k + 1;
    }
  }
  if (!stack.empty()) return "unclosed <" + stack.back() + ">";
  if (!root_seen) return "no root element";
  return "";
}

// ------------------------------------------------------------ SVG reading
std::string attr(const std::string& tag, const std::string& name) {
  const std::regex re("\\s" + name + "=\"([^\"]*)\"");
  std::smatch m;
  return std::regex_search(tag, m, re) ? m[1].str() : std::string();
}
std::vector<double> numbers(const std::string& text) {
  std::vector<double> v;
  std::istringstream in(text);
  double d;
  while (in >> d) v.push_back(d);
  return v;
}

struct SvgSeries {
  std::string label;
  int n = 0;
  std::vector<double> x, y;    // data-x, data-y
  std::vector<double> px, py;  // polyline pixels
};
struct SvgPanel {
  double x_min, x_max, y_min, y_max, left, right, top, bottom;
  std::map<std::string, SvgSeries> series;  // by series id (without "series-PANEL-")
};

std::map<std::string, SvgPanel> read_svg(const std::string& svg) {
  std::map<std::string, SvgPanel> out;
  const std::regex panel_re("<g id=\"panel-([^\"]*)\" class=\"panel\"[^>]*>");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), panel_re); it != std::sregex_iterator(); ++it) {
    const std::string tag = it->str(), id = (*it)[1].str();
    SvgPanel p{};
    p.x_min = std::stod(attr(tag, "data-x-min"));
    p.x_max = std::stod(attr(tag, "data-x-max"));
    p.y_min = std::stod(attr(tag, "data-y-min"));
    p.y_max = std::stod(attr(tag, "data-y-max"));
    p.left = std::stod(attr(tag, "data-left"));
    p.right = std::stod(attr(tag, "data-right"));
    p.top = std::stod(attr(tag, "data-top"));
    p.bottom = std::stod(attr(tag, "data-bottom"));
    const std::size_t begin = static_cast<std::size_t>(it->position()), end = svg.find("\n</g>\n<g id=\"panel-", begin);
    const std::string body = svg.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    const std::regex s_re("<g id=\"series-" + id + "-([^\"]*)\" class=\"series\"[^>]*>([\\s\\S]*?)</g>");
    for (auto st = std::sregex_iterator(body.begin(), body.end(), s_re); st != std::sregex_iterator(); ++st) {
      const std::string stag = st->str();
      SvgSeries s;
      s.label = attr(stag, "data-label");
      s.n = std::stoi(attr(stag, "data-n"));
      s.x = numbers(attr(stag, "data-x"));
      s.y = numbers(attr(stag, "data-y"));
      std::smatch pm;
      const std::string inner = (*st)[2].str();
      if (std::regex_search(inner, pm, std::regex("<polyline[^>]* points=\"([^\"]*)\""))) {
        std::string pts = pm[1].str();
        std::replace(pts.begin(), pts.end(), ',', ' ');
        const std::vector<double> v = numbers(pts);
        for (std::size_t k = 0; k + 1 < v.size(); k += 2) {
          s.px.push_back(v[k]);
          s.py.push_back(v[k + 1]);
        }
      }
      p.series[(*st)[1].str()] = s;
    }
    out[id] = p;
  }
  return out;
}

// ------------------------------------------------------ synthetic results
// CL = 0.05 alpha + 0.02/hb + 0.01 delta, CM = -0.1 CL + 0.001 delta (free
// air: no 0.02/hb term); flap derivative dCL/ddelta = 0.01 + 0.001/hb.
double cl_of(double alpha, const double* hb, double delta) { return 0.05 * alpha + (hb ? 0.02 / *hb : 0.0) + 0.01 * delta; }
double cm_of(double cl, double delta) { return -0.1 * cl + 0.001 * delta; }
// CD = 0.3 CL^2 + 0.001 delta, CDi_trefftz = 0.2 CL^2.
double cd_of(double cl, double delta) { return 0.3 * cl * cl + 0.001 * delta; }

json synthetic_result(const std::vector<double>& alphas, const std::vector<double>& hbs, bool free_air,
                      const std::vector<double>& deltas, bool derivatives, double aspect_ratio = 1.8) {
  json doc;
  doc["schema"] = "vlmfig-result/1";
  doc["variant"] = "reference";
  doc["solver"] = "modern";
  doc["geometry"] = {{"span", 1.0}, {"area", 1.0 / aspect_ratio}, {"aspect_ratio", aspect_ratio}, {"mean_chord", 0.5}};
  doc["reference"] = {{"area", 1.0 / aspect_ratio}, {"chord", 1.0}, {"moment_x", 0.6}};
  json pts = json::array();
  std::vector<std::optional<double>> heights;
  if (free_air) heights.push_back(std::nullopt);
  for (double h : hbs) heights.push_back(h);
  for (double d : deltas)
    for (const auto& h : heights)
      for (double a : alphas) {
        json p;
        p["alpha_deg"] = a;
        p["height_over_span"] = h ? json(*h) : json(nullptr);
        p["flap_deflections_deg"] = json::array({d});
        const double cl = cl_of(a, h ? &*h : nullptr, d);
        p["CL"] = cl;
        p["CL_potential"] = 0.6 * cl;
        p["CL_vortex"] = 0.4 * cl;
        p["CM"] = cm_of(cl, d);
        p["CM_potential"] = 0.0;
        p["CM_vortex"] = 0.0;
        p["CD"] = cd_of(cl, d);
        p["CDi_trefftz"] = 0.2 * cl * cl;
        if (derivatives)
          p["derivatives"] = {{"dCL_ddelta_per_deg", {0.01 + (h ? 0.001 / *h : 0.0)}}, {"dCM_ddelta_per_deg", {0.001}}};
        pts.push_back(p);
      }
  doc["points"] = pts;
  return doc;
}

fs::path repo_root() { return fs::path(VLMFIG_EXAMPLES_DIR).parent_path(); }

// %.12g keeps 12 significant digits: relative error below 5e-12.
constexpr double kDataRel = 1e-11;

}  // namespace

TEST(PlotSvg, NiceAxisCoversTheRangeWithRoundSteps) {
  for (auto [lo, hi] : std::vector<std::pair<double, double>>{{0, 25}, {-0.013, 0.41}, {3, 3}, {-7e-4, -2e-4}, {0, 1e6}}) {
    const vlmfig::plot::Axis a = vlmfig::plot::nice_axis(lo, hi);
    EXPECT_LE(a.lo, std::min(lo, hi));
    EXPECT_GE(a.hi, std::max(lo, hi));
    EXPECT_LT(a.lo, a.hi);
    const double m = a.step / std::pow(10.0, std::floor(std::log10(a.step)));
    // mantissa 1, 2 or 5 (to the rounding of pow/log10)
    EXPECT_TRUE(std::fabs(m - 1) < 1e-9 || std::fabs(m - 2) < 1e-9 || std::fabs(m - 5) < 1e-9) << a.step;
    EXPECT_GE(a.ticks.size(), 2u);
    EXPECT_LE(a.ticks.size(), 12u);  // about 5 intervals, at most twice that
  }
}

TEST(PlotSvg, SeriesValuesAndPixelsRoundTrip) {
  vlmfig::plot::Figure f;
  f.title = "t <&> \"q\"";
  vlmfig::plot::Panel p;
  p.id = "P";
  p.series.push_back({"a b", "label & <x>", {0.0, 1.5, 3.25}, {-1.0, 2.0, 0.125}});
  f.panels.push_back(p);
  const std::string svg = vlmfig::plot::render_svg(f);
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_EQ(svg, vlmfig::plot::render_svg(f));  // deterministic
  const auto panels = read_svg(svg);
  ASSERT_EQ(panels.count("P"), 1u);
  const SvgPanel& sp = panels.at("P");
  ASSERT_EQ(sp.series.count("a_b"), 1u);  // sanitised id
  const SvgSeries& s = sp.series.at("a_b");
  EXPECT_EQ(s.label, "label &amp; &lt;x&gt;");
  ASSERT_EQ(s.n, 3);
  ASSERT_EQ(s.px.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(s.x[i], p.series[0].x[i]);
    EXPECT_DOUBLE_EQ(s.y[i], p.series[0].y[i]);
    // Pixels have 2 decimals: half a hundredth of a pixel over the plot width.
    const double x = sp.x_min + (s.px[i] - sp.left) / (sp.right - sp.left) * (sp.x_max - sp.x_min);
    const double y = sp.y_min + (sp.bottom - s.py[i]) / (sp.bottom - sp.top) * (sp.y_max - sp.y_min);
    EXPECT_NEAR(x, p.series[0].x[i], 0.005 / (sp.right - sp.left) * (sp.x_max - sp.x_min) * 1.01);
    EXPECT_NEAR(y, p.series[0].y[i], 0.005 / (sp.bottom - sp.top) * (sp.y_max - sp.y_min) * 1.01);
  }
}

TEST(PlotSweep, AllFourPlotsHoldTheExpectedSeries) {
  const std::vector<double> alphas{4, 8, 12, 16}, hbs{0.2, 0.4, 0.8}, deltas{0, 10};
  const json doc = synthetic_result(alphas, hbs, true, deltas, true);
  const auto set = vlmfig::plot::make_sweep_plots(doc, {});
  ASSERT_EQ(set.files.size(), 6u);
  EXPECT_TRUE(set.skipped.empty());
  for (const auto& [name, svg] : set.files) EXPECT_EQ(xml_problem(svg), "") << name;

  // cl_alpha: one series per (h/b, flap) = 4 heights x 2 deflections, 4 alphas each.
  const auto cl = read_svg(set.files.at("cl_alpha.svg"));
  for (const char* panel : {"CL", "CL_potential", "CL_vortex"}) {
    ASSERT_EQ(cl.count(panel), 1u) << panel;
    EXPECT_EQ(cl.at(panel).series.size(), 8u) << panel;
  }
  const SvgSeries& s = cl.at("CL").series.at("hb0.4_f10");
  EXPECT_EQ(s.label, "h/b = 0.4, delta = 10 deg");
  ASSERT_EQ(s.n, 4);
  const double hb = 0.4;
  for (std::size_t i = 0; i < alphas.size(); ++i) {
    EXPECT_DOUBLE_EQ(s.x[i], alphas[i]);
    EXPECT_TRUE(vlmfig::test::near_rel(s.y[i], cl_of(alphas[i], &hb, 10), kDataRel));
    EXPECT_TRUE(vlmfig::test::near_rel(cl.at("CL_vortex").series.at("hb0.4_f10").y[i], 0.4 * cl_of(alphas[i], &hb, 10), kDataRel));
  }
  EXPECT_EQ(cl.at("CL").series.at("free_f0").label, "free air, delta = 0 deg");

  // cm_cl: CM against CL.
  const auto cm = read_svg(set.files.at("cm_cl.svg"));
  const SvgSeries& m = cm.at("CM_CL").series.at("free_f10");
  ASSERT_EQ(m.n, 4);
  for (std::size_t i = 0; i < alphas.size(); ++i) {
    const double c = cl_of(alphas[i], nullptr, 10);
    EXPECT_TRUE(vlmfig::test::near_rel(m.x[i], c, kDataRel));
    EXPECT_TRUE(vlmfig::test::near_rel(m.y[i], cm_of(c, 10), kDataRel));
  }

  // drag_polar: CL against CD and against CDi_trefftz (two panels), per (h/b, flap).
  const auto dp = read_svg(set.files.at("drag_polar.svg"));
  EXPECT_EQ(dp.at("CL_CD").series.size(), 8u);
  EXPECT_EQ(dp.at("CL_CDi_trefftz").series.size(), 8u);
  const SvgSeries& pc = dp.at("CL_CD").series.at("free_f10");
  const SvgSeries& pt = dp.at("CL_CDi_trefftz").series.at("free_f10");
  ASSERT_EQ(pc.n, 4);
  ASSERT_EQ(pt.n, 4);
  for (std::size_t i = 0; i < alphas.size(); ++i) {
    const double c = cl_of(alphas[i], nullptr, 10);
    EXPECT_TRUE(vlmfig::test::near_rel(pc.x[i], cd_of(c, 10), kDataRel));
    EXPECT_TRUE(vlmfig::test::near_rel(pc.y[i], c, kDataRel));
    EXPECT_TRUE(vlmfig::test::near_rel(pt.x[i], 0.2 * c * c, kDataRel));
  }

  // lift_to_drag: CL / CD against alpha (every point here has CL > 0, CD > 0).
  const auto ld = read_svg(set.files.at("lift_to_drag.svg"));
  const SvgSeries& lo = ld.at("LD_alpha").series.at("free_f10");
  ASSERT_EQ(lo.n, 4);
  for (std::size_t i = 0; i < alphas.size(); ++i) {
    const double c = cl_of(alphas[i], nullptr, 10);
    EXPECT_TRUE(vlmfig::test::near_rel(lo.y[i], c / cd_of(c, 10), kDataRel));
  }

  // One channel per sweep variable: the legend names them and lists each
  // value once (4 heights + 2 deflections, not 8 combinations).
  const std::string& cls = set.files.at("cl_alpha.svg");
  EXPECT_NE(cls.find(">colour: h/b; line and marker: flap deflection(s) delta<"), std::string::npos);
  for (const char* entry : {">h/b = 0.2<", ">free air<", ">delta = 0 deg<", ">delta = 10 deg<"})
    EXPECT_NE(cls.find(entry), std::string::npos) << entry;
  EXPECT_EQ(cls.find(">h/b = 0.2, delta = 0 deg<"), std::string::npos);  // no combined entry

  // ground_effect: per (alpha, flap), relative to free air: Delta CL = 0.02/hb, Delta CM = -0.1 Delta CL.
  const auto ge = read_svg(set.files.at("ground_effect.svg"));
  EXPECT_EQ(ge.at("dCL").series.size(), 8u);
  const SvgSeries& d = ge.at("dCL").series.at("a12_f0");
  ASSERT_EQ(d.n, 3);
  for (std::size_t i = 0; i < hbs.size(); ++i) {
    EXPECT_DOUBLE_EQ(d.x[i], hbs[i]);
    // the difference of two %.17g-exact doubles of size ~1: absolute 1e-12
    EXPECT_NEAR(d.y[i], 0.02 / hbs[i], 1e-12);
    EXPECT_NEAR(ge.at("dCM").series.at("a12_f0").y[i], -0.1 * 0.02 / hbs[i], 1e-12);
  }

  // control_derivatives: per (flap, alpha, setting), against h/b.
  const auto cd = read_svg(set.files.at("control_derivatives.svg"));
  EXPECT_EQ(cd.at("dCL_ddelta").series.size(), 8u);
  const SvgSeries& k = cd.at("dCL_ddelta").series.at("flap0_a16_f10");
  ASSERT_EQ(k.n, 3);
  for (std::size_t i = 0; i < hbs.size(); ++i)
    EXPECT_TRUE(vlmfig::test::near_rel(k.y[i], 0.01 + 0.001 / hbs[i], kDataRel));
}

TEST(PlotSweep, GroundEffectFallsBackToTheLargestHeight) {
  const json doc = synthetic_result({10}, {0.1, 0.3, 0.9}, false, {0}, false);
  const auto set = vlmfig::plot::make_sweep_plots(doc, {});
  ASSERT_EQ(set.files.count("ground_effect.svg"), 1u);
  const auto ge = read_svg(set.files.at("ground_effect.svg"));
  const SvgSeries& d = ge.at("dCL").series.at("a10_f0");
  EXPECT_NE(d.label.find("ref. h/b = 0.9"), std::string::npos) << d.label;
  ASSERT_EQ(d.n, 3);
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(d.y[i], 0.02 / d.x[i] - 0.02 / 0.9, 1e-12);  // as above
  // One alpha per setting, no derivatives: the other plots are skipped with a reason.
  EXPECT_EQ(set.files.size(), 1u);
  ASSERT_EQ(set.skipped.size(), 5u);
  EXPECT_NE(set.skipped[0].find("cl_alpha.svg: no flap/height setting has more than one alpha"), std::string::npos);
  EXPECT_NE(set.skipped[2].find("drag_polar.svg"), std::string::npos);
  EXPECT_NE(set.skipped[3].find("lift_to_drag.svg"), std::string::npos);
  EXPECT_NE(set.skipped[4].find("control_derivatives.svg"), std::string::npos);
}

TEST(PlotSweep, RefusesADocumentThatIsNotAResult) {
  EXPECT_THROW(vlmfig::plot::make_sweep_plots(json{{"schema", "other"}}, {}), std::runtime_error);
  json doc = synthetic_result({1, 2}, {}, true, {0}, false);
  doc["points"][1].erase("CL");
  try {
    vlmfig::plot::make_sweep_plots(doc, {});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("points[1].CL"), std::string::npos) << e.what();
  }
}

// Rows of validation_data/polhamus_tnd3767_fig12 read here with a plain CSV
// split (not through report::DataSet): A = 1.0, the given reference, not a
// digitiser anchor; alpha <= 20 deg are compared points, above are reported
// separately (the data set's [[report_separately]] rule).
static std::pair<int, int> polhamus_rows(const std::string& ref) {
  std::ifstream in(repo_root() / "validation_data/polhamus_tnd3767_fig12/delta_CL_alpha.csv");
  std::string line;
  int compared = 0, separate = 0;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<std::string> c;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) c.push_back(cell);
    if (c.size() < 10 || std::stod(c[0]) != 1.0 || c[2] != ref || c[9] == "1") continue;
    (std::stod(c[5]) > 20.0 ? separate : compared)++;
  }
  return {compared, separate};
}

TEST(PlotSweep, OverlaysPolhamusDataOnAMatchingPointedDelta) {
  vlmfig::plot::PlotOptions opt;
  opt.data_root = repo_root();
  opt.shape = vlmfig::plot::PlanformShape{true, ""};
  // A = 0.99 is within the 2 % tolerance of the A = 1.0 wing.
  const auto set = vlmfig::plot::make_sweep_plots(synthetic_result({5, 10, 15}, {}, true, {0}, false, 0.99), opt);
  const auto cl = read_svg(set.files.at("cl_alpha.svg"));
  const auto& series = cl.at("CL").series;
  const auto [c13, s13] = polhamus_rows("Ref. 13");
  const auto [c12, s12] = polhamus_rows("Ref. 12");
  ASSERT_GT(c13, 0);
  ASSERT_EQ(series.count("exp_polhamus_tnd3767_fig12_A1.0_ref13"), 1u);
  EXPECT_EQ(series.at("exp_polhamus_tnd3767_fig12_A1.0_ref13").n, c13);
  EXPECT_EQ(series.at("exp_polhamus_tnd3767_fig12_A1.0_ref12").n, c12);
  if (s13 > 0) {
    EXPECT_EQ(series.at("exp_polhamus_tnd3767_fig12_A1.0_ref13_separate").n, s13);
  }
  if (s12 > 0) {
    EXPECT_EQ(series.at("exp_polhamus_tnd3767_fig12_A1.0_ref12_separate").n, s12);
  }
  for (const auto& [id, s] : series) EXPECT_EQ(id.find("A2.0"), std::string::npos) << id;  // the other wing not drawn

  // Not a pointed delta, another aspect ratio, or no free-air clean point: no overlay.
  auto overlays = [&](const json& doc, const vlmfig::plot::PlotOptions& o) {
    const auto s = vlmfig::plot::make_sweep_plots(doc, o);
    int n = 0;
    const auto panels = read_svg(s.files.at("cl_alpha.svg"));
    for (const auto& [id, ser] : panels.at("CL").series) n += id.rfind("exp_", 0) == 0;
    return n;
  };
  vlmfig::plot::PlotOptions cropped = opt;
  cropped.shape = vlmfig::plot::PlanformShape{false, "tip chord 0.1"};
  EXPECT_EQ(overlays(synthetic_result({5, 10}, {}, true, {0}, false, 1.0), cropped), 0);
  EXPECT_EQ(overlays(synthetic_result({5, 10}, {}, true, {0}, false, 1.5), opt), 0);
  EXPECT_EQ(overlays(synthetic_result({5, 10}, {0.3}, false, {0}, false, 1.0), opt), 0);
  EXPECT_EQ(overlays(synthetic_result({5, 10}, {}, true, {5}, false, 1.0), opt), 0);
}

namespace {
int run_cli(const std::string& args, std::string* out = nullptr) {
  const std::string cmd = std::string(VLMFIG_CLI) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::string o;
  std::array<char, 4096> buf{};
  while (p && fgets(buf.data(), buf.size(), p)) o += buf.data();
  const int st = p ? pclose(p) : -1;
  if (out) *out = o;
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}
fs::path fresh_dir(const std::string& name) {
  const fs::path d = vlmfig_test::process_scratch() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}
}  // namespace

TEST(PlotCli, PlotCommandWritesTheSupportedFilesAndSaysWhatItSkipped) {
  const fs::path d = fresh_dir("cmd");
  std::ofstream(d / "r.json") << synthetic_result({4, 8}, {}, true, {0}, false).dump(2);
  std::string out;
  ASSERT_EQ(run_cli("plot " + (d / "r.json").string() + " --out " + (d / "svg").string(), &out), 0) << out;
  EXPECT_TRUE(fs::exists(d / "svg/cl_alpha.svg"));
  EXPECT_TRUE(fs::exists(d / "svg/cm_cl.svg"));
  EXPECT_FALSE(fs::exists(d / "svg/ground_effect.svg"));
  EXPECT_NE(out.find("skipped ground_effect.svg"), std::string::npos) << out;
  EXPECT_NE(out.find("skipped control_derivatives.svg"), std::string::npos) << out;
  fs::remove_all(d);
}

TEST(PlotCli, BadOutputDirectoryIsExit2BeforeComputing) {
  const fs::path d = fresh_dir("bad");
  std::ofstream(d / "file") << "x";
  std::ofstream(d / "r.json") << synthetic_result({4, 8}, {}, true, {0}, false).dump(2);
  std::string out;
  EXPECT_EQ(run_cli("plot " + (d / "r.json").string() + " --out " + (d / "file/sub").string(), &out), 2) << out;
  EXPECT_NE(out.find("--out"), std::string::npos) << out;
  // run --plot into an impossible directory: exit 2, and no result file written.
  const std::string cs = std::string(VLMFIG_EXAMPLES_DIR) + "/free_air_sweep.toml";
  EXPECT_EQ(run_cli("run " + cs + " -o " + (d / "res.json").string() + " --plot " + (d / "file/sub").string(), &out), 2)
      << out;
  EXPECT_NE(out.find("--plot"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(d / "res.json"));
  EXPECT_FALSE(fs::exists(d / "res.json.partial"));
  fs::remove_all(d);
}

TEST(PlotCli, RunPlotMatchesPlotOfItsJson) {
  const fs::path d = fresh_dir("run");
  const std::string cs = std::string(VLMFIG_EXAMPLES_DIR) + "/free_air_sweep.toml";
  std::string out;
  ASSERT_EQ(run_cli("run " + cs + " -o " + (d / "r.json").string() + " --plot " + (d / "a").string(), &out), 0) << out;
  ASSERT_EQ(run_cli("plot " + (d / "r.json").string() + " --case " + cs + " --out " + (d / "b").string(), &out), 0) << out;
  // Same figures, except the title prefix (case file name vs result file name).
  auto body = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    std::string s = ss.str();
    s = std::regex_replace(s, std::regex("<title>[^<]*</title>"), "");
    return std::regex_replace(s, std::regex("font-weight=\"bold\">[^<]*<"), "font-weight=\"bold\"><");
  };
  ASSERT_TRUE(fs::exists(d / "a/cl_alpha.svg"));
  EXPECT_EQ(body(d / "a/cl_alpha.svg"), body(d / "b/cl_alpha.svg"));
  EXPECT_EQ(xml_problem(body(d / "a/cm_cl.svg")), "");
  fs::remove_all(d);
}

// The VTK XML files (io/vtk.hpp) pass the same well-formedness check.
TEST(PlotXml, VtkFilesAreWellFormed) {
  const vlmfig::Case c = vlmfig::io::parse_case(R"(
[planform]
leading_edge_sweep_deg = 70.0
[lattice]
chordwise = 3
spanwise = 2
[wake]
model = "flat"
[flight]
alpha_deg = 10.0
height_over_span = [0.5]
)");
  const vlmfig::OperatingPoint op = vlmfig::operating_points(c).at(0);
  const vlmfig::PointSolution s = vlmfig::solve_point(c, op);
  const vlmfig::GroundPlane gp = vlmfig::make_ground_plane(0.5 * s.planform.span, 10.0 * 3.14159265358979 / 180.0, false);
  EXPECT_EQ(xml_problem(vlmfig::io::vtp_lattice(s.lattice, s.gamma, {}, 1.0, true, "a -- b <c>")), "");
  EXPECT_EQ(xml_problem(vlmfig::io::vtp_control_points(s.lattice, s.gamma, {}, 2.0, false)), "");
  EXPECT_EQ(xml_problem(vlmfig::io::vtp_wake(s.wake, &gp, 1.0, true)), "");
  EXPECT_EQ(xml_problem(vlmfig::io::pvd_collection({{0.0, 0, "a&b.vtp"}, {1.0, 2, "c.vtp"}})), "");
}

// Legends, titles and notes stay inside the picture at any series count
// (issue 29; the ctest plots_inside_their_picture checks every CLI figure
// with tests/plots/check_svg.py): every text's baseline lies inside the
// viewBox, and wrapped lines are no wider than their room.
TEST(PlotSvg, LegendTitlesAndNotesGrowTheFigure) {
  auto figure = [](int n) {
    vlmfig::plot::Figure f;
    f.title = std::string(300, 'x') + " a long title that must wrap " + std::string(40, 'y');
    f.columns = 2;
    for (int p = 0; p < 2; ++p) {
      vlmfig::plot::Panel pan;
      pan.id = "p" + std::to_string(p);
      pan.title = "a panel title long enough to need two lines in a cell of six hundred and sixty pixels, surely";
      for (int k = 0; k < n; ++k)
        pan.series.push_back({"s" + std::to_string(k), "series number " + std::to_string(k) + " with a label", {0.0, 1.0},
                              {0.0, static_cast<double>(k)}});
      f.panels.push_back(pan);
    }
    for (int k = 0; k < n; ++k) f.notes.push_back("note " + std::to_string(k) + ": " + std::string(200, 'n'));
    return vlmfig::plot::render_svg(f);
  };
  auto height = [](const std::string& svg) {
    std::smatch m;
    std::regex_search(svg, m, std::regex("viewBox=\"0 0 ([0-9.]+) ([0-9.]+)\""));
    return std::stod(m[2]);
  };
  const std::string small = figure(2), big = figure(40);
  EXPECT_GT(height(big), height(small) + 40 * 13.0);  // the notes alone add a line each
  const double H = height(big);
  const std::regex text_y("<text[^>]* y=\"([0-9.]+)\"");
  int texts = 0;
  for (std::sregex_iterator it(big.begin(), big.end(), text_y), end; it != end; ++it, ++texts)
    EXPECT_LE(std::stod((*it)[1]), H) << (*it)[0];
  EXPECT_GT(texts, 120);  // 80 legend entries, 40 notes and more
  for (const std::string& line : vlmfig::plot::wrap_text(std::string(50, 'w') + " and more words here", 200, 10))
    EXPECT_LE(vlmfig::plot::text_width(line, 10), 200.0) << line;
}
