// plot/svg.hpp - a small deterministic SVG chart writer: figures of one or
// more panels, each with axes, "nice" ticks, grid, labels, a legend and
// series drawn as lines and/or markers.
//
// Output is a pure function of the input (fixed number formatting, no
// timestamps, no locale), so committed figures can be compared byte for
// byte. Every series is one <g id="series-PANEL-SERIES" class="series">
// holding its values exactly in data-x / data-y (space-separated, %.12g)
// and data-n (point count); every panel is one <g id="panel-PANEL"
// class="panel"> with its axis transform in data-x-min, data-x-max,
// data-y-min, data-y-max (data range of the axes) and data-left,
// data-right, data-top, data-bottom (their pixel positions), so a reader
// can map polyline coordinates back to values:
//   x = x_min + (px - left) / (right - left) * (x_max - x_min)
//   y = y_min + (bottom - py) / (bottom - top) * (y_max - y_min)
// Non-finite values are skipped (never written).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace vlmfig::plot {

enum class Style { line, markers, line_markers };

struct Series {
  std::string id;     // unique within its panel; characters [A-Za-z0-9_.-] (others become '_')
  std::string label;  // legend text
  std::vector<double> x, y;
  Style style = Style::line_markers;
  int color = -1;       // palette index; -1: the series' position in the panel
  bool hollow = false;  // open markers
  bool dashed = false;  // dashed line
};

struct Panel {
  std::string id;  // unique within the figure; [A-Za-z0-9_.-]
  std::string title, x_label, y_label;
  std::vector<Series> series;
  std::optional<std::pair<double, double>> x_range, y_range;  // default: from the data, widened to ticks
};

struct Figure {
  std::string title;
  std::vector<Panel> panels;
  int columns = 1;                 // panels per row
  std::vector<std::string> notes;  // lines of small text under the panels
};

// Axis with round tick spacing (1, 2 or 5 times a power of ten) covering
// [lo, hi]; a degenerate range is widened.
struct Axis {
  double lo = 0.0, hi = 1.0, step = 0.2;
  std::vector<double> ticks;
};
Axis nice_axis(double lo, double hi, int target_intervals = 5);

std::string render_svg(const Figure& f);

// Deterministic number text: %.12g, "-0" written as "0".
std::string number_text(double v);
// Identifier with characters outside [A-Za-z0-9_.-] replaced by '_'.
std::string sanitize_id(std::string_view s);

}  // namespace vlmfig::plot
