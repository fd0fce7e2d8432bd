// plot/study_plots.cpp - see plot/study_plots.hpp.
#include "vlmfig/plot/study_plots.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>
#include <vector>

#include "vlmfig/plot/svg.hpp"

namespace vlmfig::plot {
namespace {

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
const char* edge_name(FlapEdge e) { return e == FlapEdge::trailing ? "trailing" : "leading"; }

}  // namespace

std::string write_convergence_svg(const ConvergenceStudy& s) {
  Figure f;
  f.title = "Lattice convergence: " + s.title;
  f.columns = 3;
  if (s.points.empty()) return render_svg(f);
  const PointConvergence& p = s.points.front();
  for (const auto& q : p.quantities) {
    Panel pan;
    pan.id = sanitize_id(q.name);
    pan.title = q.name + " (" + to_string(q.status) + ")";
    pan.x_label = "h = 1/sqrt(panels)";
    pan.y_label = q.name + " [" + quantity_unit(q.name) + "]";
    Series v;
    v.id = "values";
    v.label = "lattices";
    for (std::size_t i = 0; i < q.values.size(); ++i)
      if (q.values[i]) {
        v.x.push_back(s.h[i]);
        v.y.push_back(*q.values[i]);
      }
    pan.series.push_back(v);
    if (q.limit) {
      Series lim;
      lim.id = "limit";
      lim.label = "Richardson limit";
      lim.style = Style::markers;
      lim.hollow = true;
      lim.x = {0.0};
      lim.y = {*q.limit};
      pan.series.push_back(lim);
      if (q.gci_abs && q.values.back()) {
        Series band;
        band.id = "gci";
        band.label = "finest +- GCI";
        band.style = Style::line;
        band.dashed = true;
        band.x = {s.h.back(), s.h.back()};
        band.y = {*q.values.back() - *q.gci_abs, *q.values.back() + *q.gci_abs};
        pan.series.push_back(band);
      }
    }
    f.panels.push_back(pan);
  }
  f.notes.push_back("Point 0: alpha " + fmt("%g", p.point.alpha_deg) + " deg, h/b " +
                    (p.point.height_over_span ? fmt("%g", *p.point.height_over_span) : std::string("free air")) +
                    "; " + std::string(to_string(s.variant)) + " variant. GCI: Roache, Fs " + fmt("%.2f", kSafetyFactorThree) +
                    " (" + fmt("%.1f", kSafetyFactorTwo) + " for two lattices).");
  return render_svg(f);
}

std::string write_trim_svg(const TrimResult& r) {
  write_trim_json(r);  // refuses a non-finite number (the figure would drop it silently)
  std::vector<const TrimPoint*> ge;  // in ground effect, by height
  const TrimPoint* free = nullptr;
  double xhi = 0.0;
  for (const TrimPoint& p : r.points) {
    if (p.height_over_span) {
      ge.push_back(&p);
      xhi = std::max(xhi, *p.height_over_span);
    } else if (!free) {
      free = &p;
    }
  }
  std::sort(ge.begin(), ge.end(),
            [](const TrimPoint* a, const TrimPoint* b) { return *a->height_over_span < *b->height_over_span; });
  const double xmax = nice_axis(0.0, xhi > 0.0 ? xhi : 1.0).hi;
  Panel panel;
  panel.id = "trim";
  panel.title = "CL = " + fmt("%.3f", r.target_CL) + ", CM = 0 about x = " + fmt("%.4f", r.moment_x) + ", flap " +
                std::to_string(r.flap) + " (" + edge_name(r.edge) + " edge)";
  panel.x_label = "h/b";
  panel.y_label = "angle (deg)";
  panel.x_range = std::make_pair(0.0, xmax);
  const char* ids[2] = {"alpha", "delta"};
  const char* labels[2] = {"alpha", "flap deflection"};
  for (int s = 0; s < 2; ++s) {
    const auto val = [s](const TrimPoint& p) { return s == 0 ? p.alpha_deg : p.deflection_deg; };
    if (!ge.empty()) {
      Series ser;
      ser.id = ids[s];
      ser.label = labels[s];
      ser.color = s;
      for (const TrimPoint* p : ge) {
        ser.x.push_back(*p->height_over_span);
        ser.y.push_back(val(*p));
      }
      panel.series.push_back(ser);
    }
    if (free) {
      Series ser;
      ser.id = std::string(ids[s]) + "_free_air";
      ser.label = std::string(labels[s]) + ", free air";
      ser.color = s;
      ser.style = Style::line;
      ser.dashed = true;
      ser.x = {0.0, xmax};
      ser.y = {val(*free), val(*free)};
      panel.series.push_back(ser);
    }
  }
  Figure fig;
  fig.title = "Trim schedule" + (r.title.empty() ? std::string() : ": " + r.title) + " (" +
              std::string(to_string(r.variant)) + ")";
  fig.panels.push_back(panel);
  fig.notes.push_back("h/b at the root-chord trailing edge; delta positive trailing edge down; dashed: free air");
  return render_svg(fig);
}

}  // namespace vlmfig::plot
