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
//
// Layout: every text is kept inside the picture at any series count. Texts
// are wrapped to the room they have, measured with text_width() (a wide
// sans-serif's advances, so a viewer's usual font fits); each panel's legend
// sits under its plot in as many columns as fit, and the figure grows to hold
// legends, wrapped titles and notes (tests/plots/check_svg.py checks every
// figure the CLI writes for the example cases).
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
  int dash = -1;        // line pattern index (0 solid; -1: from `dashed`, else from the colour's palette cycle)
  int marker = -1;      // marker shape index (0 circle, 1 square, 2 triangle, 3 diamond, 4 down-triangle; -1: from the colour's cycle)
  bool in_legend = true;  // false: the series is named by Panel::legend (a factored legend)
};

// One line of a legend that is not one series: a value of one sweep
// variable shown by one visual channel (colour, or line pattern and marker).
struct LegendEntry {
  std::string label;
  int color = -1;  // palette index; -1: neutral dark grey
  int dash = 0;    // line pattern index
  int marker = -1; // -1: no marker
};

struct Panel {
  std::string id;  // unique within the figure; [A-Za-z0-9_.-]
  std::string title, x_label, y_label;
  std::vector<Series> series;
  // Legend: `legend_title` (e.g. "colour: h/b; line and marker: delta") over
  // `legend` entries, then one entry per series with in_legend.
  std::string legend_title;
  std::vector<LegendEntry> legend;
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

// Estimated advance width in pixels of `text` at `font_size` px (a wide
// sans-serif: DejaVu Sans's advances rounded up; the same table as
// tests/plots/check_svg.py).
double text_width(std::string_view text, double font_size);
// `text` broken at spaces into lines of at most `width` px at `font_size`
// (a word longer than a line is cut); at least one line.
std::vector<std::string> wrap_text(const std::string& text, double width, double font_size);
// Number of colours of the palette (a channel with more values repeats them).
int palette_size();

// Deterministic number text: %.12g, "-0" written as "0".
std::string number_text(double v);
// Identifier with characters outside [A-Za-z0-9_.-] replaced by '_'.
std::string sanitize_id(std::string_view s);

}  // namespace vlmfig::plot
