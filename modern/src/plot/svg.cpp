// plot/svg.cpp - see plot/svg.hpp.
#include "vlmfig/plot/svg.hpp"

#include "vlmfig/io/files.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

namespace vlmfig::plot {
using io::xml_escape;

namespace {

// Colour-blind-safe palette (Okabe-Ito without its pale yellow, which is
// hard to see on white, then a dark grey and purple). Beyond the palette a
// series keeps a colour but changes its marker and line pattern (shape
// cycles below), so series k and k + 9 never look alike.
constexpr const char* kPalette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00",
                                    "#56B4E9", "#000000", "#777777", "#AA4499"};
constexpr int kPaletteSize = static_cast<int>(sizeof kPalette / sizeof kPalette[0]);

// Cell of one panel (pixels) and the plot area inside it.
constexpr double kCellW = 660, kCellH = 400;
constexpr double kLeft = 70, kRight = 200, kTop = 36, kBottom = 52;
constexpr double kTitleH = 34, kNoteH = 15;

std::string px(double v) {  // pixel coordinates: 2 decimals
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  std::string s = b;
  if (s == "-0.00") s = "0.00";
  return s;
}

std::string tick_text(double v, double step) {
  int decimals = 0;
  if (step < 1.0) decimals = static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  decimals = std::clamp(decimals, 0, 12);
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  std::string s = b;
  if (s.find_first_not_of("-0.") == std::string::npos && s[0] == '-') s.erase(0, 1);
  return s;
}

void data_range(const Panel& p, bool x_axis, double& lo, double& hi) {
  lo = INFINITY;
  hi = -INFINITY;
  for (const Series& s : p.series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      const double v = x_axis ? s.x[i] : s.y[i];
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!(lo <= hi)) lo = 0.0, hi = 1.0;
}

// Legend text: about 5.6 px per character at font-size 10 in the 160 px
// beside the plot.
constexpr std::size_t kLegendChars = 28;

std::vector<std::string> wrap(const std::string& text, std::size_t width) {
  std::vector<std::string> lines;
  std::string line, word;
  std::istringstream in(text);
  while (in >> word) {
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty() || lines.empty()) lines.push_back(line);
  return lines;
}

// Marker shape 0 circle, 1 square, 2 triangle, 3 diamond (palette cycles).
void marker(std::ostringstream& s, double x, double y, const char* color, bool hollow, int shape = 0) {
  const std::string paint = std::string("fill=\"") + (hollow ? "white" : color) + "\" stroke=\"" + color +
                            "\" stroke-width=\"1.2\"";
  switch (shape % 4) {
    case 1:
      s << "<rect x=\"" << px(x - 3.0) << "\" y=\"" << px(y - 3.0) << "\" width=\"6.00\" height=\"6.00\" " << paint
        << "/>";
      break;
    case 2:
      s << "<polygon points=\"" << px(x) << "," << px(y - 3.8) << " " << px(x + 3.5) << "," << px(y + 2.6) << " "
        << px(x - 3.5) << "," << px(y + 2.6) << "\" " << paint << "/>";
      break;
    case 3:
      s << "<polygon points=\"" << px(x) << "," << px(y - 4.0) << " " << px(x + 4.0) << "," << px(y) << " " << px(x)
        << "," << px(y + 4.0) << " " << px(x - 4.0) << "," << px(y) << "\" " << paint << "/>";
      break;
    default:
      s << "<circle cx=\"" << px(x) << "\" cy=\"" << px(y) << "\" r=\"3.2\" " << paint << "/>";
  }
}
// Line pattern of a palette cycle (sr.dashed: always "6 4").
const char* cycle_dash(int cycle) {
  static const char* kDash[] = {"", "6 4", "2 3", "8 3 2 3"};
  return kDash[cycle % 4];
}

void render_panel(std::ostringstream& s, const Panel& p, double ox, double oy) {
  double xl, xh, yl, yh;
  data_range(p, true, xl, xh);
  data_range(p, false, yl, yh);
  if (p.x_range) xl = p.x_range->first, xh = p.x_range->second;
  if (p.y_range) yl = p.y_range->first, yh = p.y_range->second;
  const Axis ax = nice_axis(xl, xh), ay = nice_axis(yl, yh);
  const double left = ox + kLeft, right = ox + kCellW - kRight, top = oy + kTop, bottom = oy + kCellH - kBottom;
  auto X = [&](double x) { return left + (x - ax.lo) / (ax.hi - ax.lo) * (right - left); };
  auto Y = [&](double y) { return bottom - (y - ay.lo) / (ay.hi - ay.lo) * (bottom - top); };
  const std::string pid = sanitize_id(p.id);
  s << "<g id=\"panel-" << pid << "\" class=\"panel\" data-x-min=\"" << number_text(ax.lo) << "\" data-x-max=\""
    << number_text(ax.hi) << "\" data-y-min=\"" << number_text(ay.lo) << "\" data-y-max=\"" << number_text(ay.hi)
    << "\" data-left=\"" << px(left) << "\" data-right=\"" << px(right) << "\" data-top=\"" << px(top)
    << "\" data-bottom=\"" << px(bottom) << "\">\n";
  s << "<text x=\"" << px(left) << "\" y=\"" << px(oy + 22) << "\" font-size=\"13\">" << xml_escape(p.title)
    << "</text>\n";
  // Grid and tick labels.
  s << "<g class=\"grid\" stroke=\"#dddddd\" stroke-width=\"1\">";
  for (double t : ax.ticks)
    s << "<line x1=\"" << px(X(t)) << "\" y1=\"" << px(top) << "\" x2=\"" << px(X(t)) << "\" y2=\"" << px(bottom)
      << "\"/>";
  for (double t : ay.ticks)
    s << "<line x1=\"" << px(left) << "\" y1=\"" << px(Y(t)) << "\" x2=\"" << px(right) << "\" y2=\"" << px(Y(t))
      << "\"/>";
  s << "</g>\n<g class=\"ticks\">";
  for (double t : ax.ticks)
    s << "<text x=\"" << px(X(t)) << "\" y=\"" << px(bottom + 16) << "\" text-anchor=\"middle\">"
      << tick_text(t, ax.step) << "</text>";
  for (double t : ay.ticks)
    s << "<text x=\"" << px(left - 6) << "\" y=\"" << px(Y(t) + 4) << "\" text-anchor=\"end\">"
      << tick_text(t, ay.step) << "</text>";
  s << "</g>\n";
  if (ay.lo < 0.0 && ay.hi > 0.0)  // zero line
    s << "<line x1=\"" << px(left) << "\" y1=\"" << px(Y(0.0)) << "\" x2=\"" << px(right) << "\" y2=\""
      << px(Y(0.0)) << "\" stroke=\"#888888\" stroke-width=\"1\"/>\n";
  s << "<rect x=\"" << px(left) << "\" y=\"" << px(top) << "\" width=\"" << px(right - left) << "\" height=\""
    << px(bottom - top) << "\" fill=\"none\" stroke=\"#333333\" stroke-width=\"1\"/>\n";
  s << "<text x=\"" << px((left + right) / 2) << "\" y=\"" << px(bottom + 38) << "\" text-anchor=\"middle\">"
    << xml_escape(p.x_label) << "</text>\n";
  const double ymid = (top + bottom) / 2, xlab = ox + 18;
  s << "<text x=\"" << px(xlab) << "\" y=\"" << px(ymid) << "\" transform=\"rotate(-90 " << px(xlab) << " "
    << px(ymid) << ")\" text-anchor=\"middle\">" << xml_escape(p.y_label) << "</text>\n";
  // Series.
  double legend_y = top + 8;
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const Series& sr = p.series[k];
    const int ci = sr.color >= 0 ? sr.color : static_cast<int>(k);
    const char* color = kPalette[ci % kPaletteSize];
    const int cycle = ci / kPaletteSize;
    const std::string dash = sr.dashed ? "6 4" : cycle_dash(cycle);
    const std::string dash_attr = dash.empty() ? "" : " stroke-dasharray=\"" + dash + "\"";
    std::vector<std::pair<double, double>> pts;
    const std::size_t n = std::min(sr.x.size(), sr.y.size());
    for (std::size_t i = 0; i < n; ++i)
      if (std::isfinite(sr.x[i]) && std::isfinite(sr.y[i])) pts.emplace_back(sr.x[i], sr.y[i]);
    s << "<g id=\"series-" << pid << "-" << sanitize_id(sr.id) << "\" class=\"series\" data-label=\""
      << xml_escape(sr.label) << "\" data-n=\"" << pts.size() << "\" data-x=\"";
    for (std::size_t i = 0; i < pts.size(); ++i) s << (i ? " " : "") << number_text(pts[i].first);
    s << "\" data-y=\"";
    for (std::size_t i = 0; i < pts.size(); ++i) s << (i ? " " : "") << number_text(pts[i].second);
    s << "\">\n";
    if (sr.style != Style::markers && pts.size() > 1) {
      s << "<polyline fill=\"none\" stroke=\"" << color << "\" stroke-width=\"1.6\"" << dash_attr << " points=\"";
      for (std::size_t i = 0; i < pts.size(); ++i)
        s << (i ? " " : "") << px(X(pts[i].first)) << "," << px(Y(pts[i].second));
      s << "\"/>\n";
    }
    if (sr.style != Style::line || pts.size() == 1) {
      for (const auto& [x, y] : pts) marker(s, X(x), Y(y), color, sr.hollow, cycle);
      s << "\n";
    }
    s << "</g>\n";
    // Legend entry (label wrapped at spaces to the legend's width).
    const std::vector<std::string> lines = wrap(sr.label, kLegendChars);
    const double ly = legend_y, lx = right + 12;
    legend_y += 13.0 * static_cast<double>(lines.size()) + 5.0;
    s << "<g class=\"legend\">";
    if (sr.style != Style::markers)
      s << "<line x1=\"" << px(lx) << "\" y1=\"" << px(ly) << "\" x2=\"" << px(lx + 22) << "\" y2=\"" << px(ly)
        << "\" stroke=\"" << color << "\" stroke-width=\"1.6\"" << dash_attr << "/>";
    if (sr.style != Style::line) marker(s, lx + 11, ly, color, sr.hollow, cycle);
    for (std::size_t l = 0; l < lines.size(); ++l)
      s << "<text x=\"" << px(lx + 28) << "\" y=\"" << px(ly + 4 + 13.0 * static_cast<double>(l))
        << "\" font-size=\"10\">" << xml_escape(lines[l]) << "</text>";
    s << "</g>\n";
  }
  s << "</g>\n";
}

}  // namespace

Axis nice_axis(double lo, double hi, int target_intervals) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0.0, hi = 1.0;
  if (lo > hi) std::swap(lo, hi);
  if (hi - lo <= 1e-12 * std::max(1.0, std::max(std::fabs(lo), std::fabs(hi)))) {
    const double pad = lo == 0.0 ? 1.0 : 0.1 * std::fabs(lo);
    lo -= pad;
    hi += pad;
  }
  const double raw = (hi - lo) / std::max(1, target_intervals);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10.0 * mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw * (1.0 - 1e-9)) {
      step = m * mag;
      break;
    }
  Axis a;
  a.step = step;
  a.lo = std::floor(lo / step + 1e-9) * step;
  a.hi = std::ceil(hi / step - 1e-9) * step;
  if (a.hi <= a.lo) a.hi = a.lo + step;
  const long n = std::lround((a.hi - a.lo) / step);
  for (long i = 0; i <= n; ++i) {
    double t = a.lo + static_cast<double>(i) * step;
    if (std::fabs(t) < 1e-9 * step) t = 0.0;
    a.ticks.push_back(t);
  }
  return a;
}

std::string render_svg(const Figure& f) {
  const int cols = std::max(1, std::min<int>(f.columns, static_cast<int>(std::max<std::size_t>(1, f.panels.size()))));
  const int rows = static_cast<int>((f.panels.size() + static_cast<std::size_t>(cols) - 1) / static_cast<std::size_t>(cols));
  const double W = kCellW * cols;
  const double H = kTitleH + kCellH * std::max(rows, 1) + kNoteH * static_cast<double>(f.notes.size()) + 8;
  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << px(W) << "\" height=\"" << px(H) << "\" viewBox=\"0 0 "
    << px(W) << " " << px(H) << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  s << "<title>" << xml_escape(f.title) << "</title>\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"12\" y=\"22\" font-size=\"14\" font-weight=\"bold\">" << xml_escape(f.title) << "</text>\n";
  for (std::size_t i = 0; i < f.panels.size(); ++i) {
    const double ox = kCellW * static_cast<double>(i % static_cast<std::size_t>(cols));
    const double oy = kTitleH + kCellH * static_cast<double>(i / static_cast<std::size_t>(cols));
    render_panel(s, f.panels[i], ox, oy);
  }
  for (std::size_t i = 0; i < f.notes.size(); ++i)
    s << "<text class=\"note\" x=\"12\" y=\"" << px(kTitleH + kCellH * std::max(rows, 1) + kNoteH * static_cast<double>(i + 1))
      << "\" font-size=\"10\" fill=\"#444444\">" << xml_escape(f.notes[i]) << "</text>\n";
  s << "</svg>\n";
  return s.str();
}

std::string number_text(double v) {
  if (!std::isfinite(v)) throw std::invalid_argument("number_text: non-finite value");
  char b[40];
  std::snprintf(b, sizeof b, "%.12g", v);
  std::string s = b;
  if (s == "-0") s = "0";
  return s;
}

std::string sanitize_id(std::string_view in) {
  std::string o;
  for (char c : in) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '.' || c == '-';
    o += ok ? c : '_';
  }
  return o.empty() ? std::string("_") : o;
}

}  // namespace vlmfig::plot
