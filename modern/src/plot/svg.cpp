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
// hard to see on white, then Tol's wine, teal, olive, a dark grey and
// purple). A series without its own pattern (Series::dash, marker) keeps a
// colour beyond the palette but changes its marker and line pattern (shape
// cycles below), so series k and k + 12 never look alike; the sweep plots
// give every sweep variable one channel instead (plot/sweep_plots.cpp).
constexpr const char* kPalette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9",
                                    "#000000", "#882255", "#44AA99", "#999933", "#777777", "#AA4499"};
constexpr int kPaletteSize = static_cast<int>(sizeof kPalette / sizeof kPalette[0]);
constexpr const char* kNeutral = "#444444";  // legend entries of a line-pattern channel
constexpr const char* kDash[] = {"", "6 4", "2 3", "8 3 2 3", "12 4", "4 2 1 2"};
constexpr int kDashCount = static_cast<int>(sizeof kDash / sizeof kDash[0]);

// Layout (pixels). A cell holds one panel: its title (wrapped), the plot
// area, the x tick labels and axis label, then its legend (columns).
constexpr double kCellW = 660, kPlotH = 280;
constexpr double kLeft = 84, kRight = 24;           // plot area inside the cell
constexpr double kMargin = 12;                      // figure and legend side margins
constexpr double kFigTitleSize = 14, kFigTitleLine = 18;
constexpr double kPanelTitleSize = 13, kPanelTitleLine = 17;
constexpr double kLegendSize = 10, kLegendLine = 12, kLegendSymbol = 30;
constexpr double kNoteSize = 10, kNoteLine = 13;
constexpr double kBelowPlot = 50;  // x tick labels and the x axis label
// Bold text is wider than text_width's regular advances: wrap it shorter.
constexpr double kBoldFactor = 1.12;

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

// Marker shapes: 0 circle, 1 square, 2 triangle, 3 diamond, 4 down-triangle.
void marker(std::ostringstream& s, double x, double y, const char* color, bool hollow, int shape) {
  const std::string paint = std::string("fill=\"") + (hollow ? "white" : color) + "\" stroke=\"" + color +
                            "\" stroke-width=\"1.2\"";
  switch (shape % 5) {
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
    case 4:
      s << "<polygon points=\"" << px(x) << "," << px(y + 3.8) << " " << px(x + 3.5) << "," << px(y - 2.6) << " "
        << px(x - 3.5) << "," << px(y - 2.6) << "\" " << paint << "/>";
      break;
    default:
      s << "<circle cx=\"" << px(x) << "\" cy=\"" << px(y) << "\" r=\"3.2\" " << paint << "/>";
  }
}

std::string dash_attr(int dash) {
  const char* d = kDash[((dash % kDashCount) + kDashCount) % kDashCount];
  return *d ? std::string(" stroke-dasharray=\"") + d + "\"" : std::string();
}

// How series k of a panel is drawn.
struct Look {
  const char* color;
  int dash, marker;
};
Look look_of(const Series& sr, std::size_t k) {
  const int ci = sr.color >= 0 ? sr.color : static_cast<int>(k);
  const int cycle = ci / kPaletteSize;
  return {kPalette[ci % kPaletteSize], sr.dash >= 0 ? sr.dash : (sr.dashed ? 1 : cycle % kDashCount),
          sr.marker >= 0 ? sr.marker : cycle};
}

// One legend line: its symbol and its (wrapped) label.
struct LegendItem {
  std::string label;
  const char* color;
  int dash, marker;
  bool line, hollow;
};
std::vector<LegendItem> legend_items(const Panel& p) {
  std::vector<LegendItem> items;
  for (const LegendEntry& e : p.legend)
    items.push_back({e.label, e.color >= 0 ? kPalette[e.color % kPaletteSize] : kNeutral, e.dash, e.marker, true, false});
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const Series& sr = p.series[k];
    if (!sr.in_legend) continue;
    const Look lk = look_of(sr, k);
    items.push_back({sr.label, lk.color, lk.dash, sr.style == Style::line ? -1 : lk.marker, sr.style != Style::markers,
                     sr.hollow});
  }
  return items;
}

// The legend of a panel laid out in a box `width` wide: columns, the
// wrapped lines of every item, and the height.
struct LegendLayout {
  std::vector<LegendItem> items;
  std::vector<std::string> title_lines;
  std::vector<std::vector<std::string>> lines;  // per item
  int columns = 1;
  double column_w = 0, height = 0;
  std::vector<double> row_y;  // top of each row, from the legend's top
};
LegendLayout layout_legend(const Panel& p, double width) {
  LegendLayout L;
  L.items = legend_items(p);
  if (!p.legend_title.empty()) L.title_lines = wrap_text(p.legend_title, width / kBoldFactor, kLegendSize);
  double widest = 0;
  for (const LegendItem& it : L.items) widest = std::max(widest, text_width(it.label, kLegendSize));
  const double gap = 12;
  L.columns = std::clamp(static_cast<int>(width / (kLegendSymbol + widest + gap)), 1, 4);
  L.columns = std::min<int>(L.columns, std::max<int>(1, static_cast<int>(L.items.size())));
  L.column_w = width / L.columns;
  for (const LegendItem& it : L.items) L.lines.push_back(wrap_text(it.label, L.column_w - kLegendSymbol - gap, kLegendSize));
  double y = kLegendLine * static_cast<double>(L.title_lines.size()) + (L.title_lines.empty() ? 0.0 : 4.0);
  for (std::size_t i = 0; i < L.items.size(); i += static_cast<std::size_t>(L.columns)) {
    L.row_y.push_back(y);
    std::size_t rows = 1;
    for (std::size_t j = i; j < std::min(L.items.size(), i + static_cast<std::size_t>(L.columns)); ++j)
      rows = std::max(rows, L.lines[j].size());
    y += kLegendLine * static_cast<double>(rows) + 4.0;
  }
  L.height = L.items.empty() && L.title_lines.empty() ? 0.0 : y + 4.0;
  return L;
}

void render_legend(std::ostringstream& s, const LegendLayout& L, double x0, double y0) {
  if (L.height == 0.0) return;
  s << "<g class=\"legend\" font-size=\"" << px(kLegendSize) << "\">";
  for (std::size_t l = 0; l < L.title_lines.size(); ++l)
    s << "<text x=\"" << px(x0) << "\" y=\"" << px(y0 + kLegendLine * static_cast<double>(l + 1) - 2.0)
      << "\" font-weight=\"bold\">" << xml_escape(L.title_lines[l]) << "</text>";
  for (std::size_t i = 0; i < L.items.size(); ++i) {
    const LegendItem& it = L.items[i];
    const std::size_t col = i % static_cast<std::size_t>(L.columns), row = i / static_cast<std::size_t>(L.columns);
    const double lx = x0 + L.column_w * static_cast<double>(col), ly = y0 + L.row_y[row] + kLegendLine / 2;
    if (it.line)
      s << "<line x1=\"" << px(lx) << "\" y1=\"" << px(ly) << "\" x2=\"" << px(lx + 24) << "\" y2=\"" << px(ly)
        << "\" stroke=\"" << it.color << "\" stroke-width=\"1.6\"" << dash_attr(it.dash) << "/>";
    if (it.marker >= 0) marker(s, lx + 12, ly, it.color, it.hollow, it.marker);
    for (std::size_t l = 0; l < L.lines[i].size(); ++l)
      s << "<text x=\"" << px(lx + kLegendSymbol) << "\" y=\"" << px(ly + 3.5 + kLegendLine * static_cast<double>(l))
        << "\">" << xml_escape(L.lines[i][l]) << "</text>";
  }
  s << "</g>\n";
}

std::vector<std::string> panel_title_lines(const Panel& p) {
  return wrap_text(p.title, kCellW - kLeft - kRight + (kLeft - kMargin), kPanelTitleSize);
}

// top_h: room for the titles of the panel's row; returns nothing, draws.
void render_panel(std::ostringstream& s, const Panel& p, double ox, double oy, double top_h, const LegendLayout& L) {
  double xl, xh, yl, yh;
  data_range(p, true, xl, xh);
  data_range(p, false, yl, yh);
  if (p.x_range) xl = p.x_range->first, xh = p.x_range->second;
  if (p.y_range) yl = p.y_range->first, yh = p.y_range->second;
  const Axis ax = nice_axis(xl, xh), ay = nice_axis(yl, yh);
  const double left = ox + kLeft, right = ox + kCellW - kRight, top = oy + top_h, bottom = top + kPlotH;
  auto X = [&](double x) { return left + (x - ax.lo) / (ax.hi - ax.lo) * (right - left); };
  auto Y = [&](double y) { return bottom - (y - ay.lo) / (ay.hi - ay.lo) * (bottom - top); };
  const std::string pid = sanitize_id(p.id);
  s << "<g id=\"panel-" << pid << "\" class=\"panel\" data-x-min=\"" << number_text(ax.lo) << "\" data-x-max=\""
    << number_text(ax.hi) << "\" data-y-min=\"" << number_text(ay.lo) << "\" data-y-max=\"" << number_text(ay.hi)
    << "\" data-left=\"" << px(left) << "\" data-right=\"" << px(right) << "\" data-top=\"" << px(top)
    << "\" data-bottom=\"" << px(bottom) << "\">\n";
  const std::vector<std::string> tl = panel_title_lines(p);
  for (std::size_t l = 0; l < tl.size(); ++l)
    s << "<text x=\"" << px(ox + kMargin) << "\" y=\"" << px(oy + 16 + kPanelTitleLine * static_cast<double>(l))
      << "\" font-size=\"" << px(kPanelTitleSize) << "\">" << xml_escape(tl[l]) << "</text>\n";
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
  for (std::size_t k = 0; k < p.series.size(); ++k) {
    const Series& sr = p.series[k];
    const Look lk = look_of(sr, k);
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
      s << "<polyline fill=\"none\" stroke=\"" << lk.color << "\" stroke-width=\"1.6\"" << dash_attr(lk.dash)
        << " points=\"";
      for (std::size_t i = 0; i < pts.size(); ++i)
        s << (i ? " " : "") << px(X(pts[i].first)) << "," << px(Y(pts[i].second));
      s << "\"/>\n";
    }
    if (sr.style != Style::line || pts.size() == 1) {
      for (const auto& [x, y] : pts) marker(s, X(x), Y(y), lk.color, sr.hollow, lk.marker);
      s << "\n";
    }
    s << "</g>\n";
  }
  render_legend(s, L, ox + kMargin, bottom + kBelowPlot);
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
  const std::size_t np = f.panels.size();
  const std::size_t cols = static_cast<std::size_t>(std::max(1, std::min<int>(f.columns, static_cast<int>(std::max<std::size_t>(1, np)))));
  const std::size_t rows = std::max<std::size_t>(1, (np + cols - 1) / cols);
  const double W = kCellW * static_cast<double>(cols);
  const std::vector<std::string> title = wrap_text(f.title, (W - 2 * kMargin) / kBoldFactor, kFigTitleSize);
  const double title_h = kFigTitleLine * static_cast<double>(title.size()) + 14;
  // Rows: the tallest title and legend of the row's panels.
  std::vector<LegendLayout> legends;
  for (const Panel& p : f.panels) legends.push_back(layout_legend(p, kCellW - 2 * kMargin));
  std::vector<double> row_top(rows + 1, title_h), top_h(rows, 0.0);
  for (std::size_t r = 0; r < rows; ++r) {
    double legend_h = 0, lines = 1;
    for (std::size_t i = r * cols; i < std::min(np, (r + 1) * cols); ++i) {
      lines = std::max(lines, static_cast<double>(panel_title_lines(f.panels[i]).size()));
      legend_h = std::max(legend_h, legends[i].height);
    }
    top_h[r] = 16 + kPanelTitleLine * lines;
    row_top[r + 1] = row_top[r] + top_h[r] + kPlotH + kBelowPlot + legend_h + 8;
  }
  std::vector<std::string> notes;
  for (const std::string& n : f.notes)
    for (std::string& l : wrap_text(n, W - 2 * kMargin, kNoteSize)) notes.push_back(std::move(l));
  const double H = row_top[rows] + kNoteLine * static_cast<double>(notes.size()) + 8;
  std::ostringstream s;
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << px(W) << "\" height=\"" << px(H) << "\" viewBox=\"0 0 "
    << px(W) << " " << px(H) << "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  s << "<title>" << xml_escape(f.title) << "</title>\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (std::size_t l = 0; l < title.size(); ++l)
    s << "<text x=\"" << px(kMargin) << "\" y=\"" << px(22 + kFigTitleLine * static_cast<double>(l))
      << "\" font-size=\"14\" font-weight=\"bold\">" << xml_escape(title[l]) << "</text>\n";
  for (std::size_t i = 0; i < np; ++i) {
    const double ox = kCellW * static_cast<double>(i % cols);
    render_panel(s, f.panels[i], ox, row_top[i / cols], top_h[i / cols], legends[i]);
  }
  for (std::size_t i = 0; i < notes.size(); ++i)
    s << "<text class=\"note\" x=\"" << px(kMargin) << "\" y=\"" << px(row_top[rows] + kNoteLine * static_cast<double>(i + 1))
      << "\" font-size=\"10\" fill=\"#444444\">" << xml_escape(notes[i]) << "</text>\n";
  s << "</svg>\n";
  return s.str();
}

double text_width(std::string_view text, double font_size) {
  // Advances in em, rounded up from DejaVu Sans (the widest common
  // sans-serif): digits and most lower case 0.64, capitals 0.78, m w M W %
  // @ 1.0, i l j t f punctuation and space 0.36. UTF-8 continuation bytes
  // add nothing.
  static const std::string_view narrow = "il.,:;'|!()[]ijtf ", wide = "mwMW%@", upper = "ABCDEFGHJKLNOPQRSTUVXYZ&";
  double w = 0;
  for (char c : text) {
    if ((static_cast<unsigned char>(c) & 0xC0) == 0x80) continue;
    if (narrow.find(c) != std::string_view::npos) w += 0.36;
    else if (wide.find(c) != std::string_view::npos) w += 1.0;
    else if (upper.find(c) != std::string_view::npos) w += 0.78;
    else w += 0.64;
  }
  return w * font_size;
}

std::vector<std::string> wrap_text(const std::string& text, double width, double font_size) {
  std::vector<std::string> lines;
  std::string line, word;
  std::istringstream in(text);
  auto fits = [&](const std::string& t) { return text_width(t, font_size) <= width; };
  while (in >> word) {
    while (!fits(word) && word.size() > 1) {  // cut a word longer than a line
      if (!line.empty()) lines.push_back(line), line.clear();
      std::size_t n = word.size() - 1;
      while (n > 1 && !fits(word.substr(0, n))) --n;
      lines.push_back(word.substr(0, n));
      word.erase(0, n);
    }
    const std::string joined = line.empty() ? word : line + " " + word;
    if (!line.empty() && !fits(joined)) {
      lines.push_back(line);
      line = word;
    } else {
      line = joined;
    }
  }
  if (!line.empty() || lines.empty()) lines.push_back(line);
  return lines;
}

int palette_size() { return kPaletteSize; }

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
