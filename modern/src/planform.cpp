// planform.cpp - GEOM (area/span), FOUND and TEFIND of TOO.FOR.
#include "vlmfig/planform.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace vlmfig {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;

// Piecewise-linear edge x(y) = sum of (dy * slope) over segments, with
// slopes[i] applying between breaks[i-1] and breaks[i] (breaks[-1] = 0).
double piecewise(double y, const std::vector<double>& breaks, const std::vector<double>& slopes) {
  double x = 0.0;
  double y0 = 0.0;
  for (std::size_t i = 0; i < slopes.size(); ++i) {
    const double y1 = i < breaks.size() ? breaks[i] : std::max(y, y0);
    if (y <= y1 || i + 1 == slopes.size()) return x + (y - y0) * slopes[i];
    x += (y1 - y0) * slopes[i];
    y0 = y1;
  }
  return x;
}

std::vector<double> le_slopes(const std::vector<double>& sweep) {
  std::vector<double> s;
  for (double a : sweep) s.push_back(1.0 / std::tan(a));
  return s;
}
std::vector<double> te_slopes(const std::vector<double>& tweep) {
  std::vector<double> s;
  for (double a : tweep) s.push_back(std::tan(a));
  return s;
}
}  // namespace

namespace {
// Elliptic chord / root chord at y (clamped to the tip).
double elliptic_chord(double y, double s) noexcept {
  const double eta = std::min(std::fabs(y) / s, 1.0);
  return std::sqrt((1.0 - eta) * (1.0 + eta));
}
}  // namespace

double PlanformGeometry::true_x_leading_edge(double y) const noexcept {
  switch (shape) {
    case PlanformKind::trapezoid: return std::fabs(y) * le_tan;
    case PlanformKind::elliptic: return 0.25 * (1.0 - elliptic_chord(y, semi_span));
    case PlanformKind::delta: break;
  }
  return piecewise(y, le_crank_y, le_slopes(sweep_rad));
}

double PlanformGeometry::chord(double y) const noexcept {
  return 1.0 + trailing_edge_extra(y) - x_leading_edge(y);
}

double PlanformGeometry::x_leading_edge(double y) const noexcept {
  if (shape != PlanformKind::delta) return true_x_leading_edge(y);
  // FOUND: IF (CORE .LE. CRAN(1) .OR. (CRAN(1)-CORE) .LT. .0000001) -> always true.
  if (!cranks_used || le_crank_y.empty()) return y / std::tan(sweep_rad[0]);
  return true_x_leading_edge(y);
}

double PlanformGeometry::leading_edge_angle(double y) const noexcept {
  if (shape == PlanformKind::trapezoid) return sweep_rad[0];
  if (shape == PlanformKind::elliptic) {
    // Angle from the x axis of the tangent (dx, dy) of x_LE = (1 - c)/4:
    // dx/dy = y / (4 s^2 c), so the angle is atan2(4 s^2 c, y): 90 deg at
    // the root, 0 at the tip.
    const double s = semi_span;
    return std::atan2(4.0 * s * s * elliptic_chord(y, s), std::fabs(y));
  }
  if (!cranks_used || le_crank_y.empty()) return sweep_rad[0];
  std::size_t seg = 0;
  while (seg < le_crank_y.size() && y > le_crank_y[seg]) ++seg;
  return sweep_rad[seg];
}

double PlanformGeometry::trailing_edge_extra(double y) const noexcept {
  if (shape == PlanformKind::trapezoid)
    return std::fabs(y) * le_tan - (1.0 - tip_chord) * std::min(std::fabs(y) / semi_span, 1.0);
  if (shape == PlanformKind::elliptic) return 0.75 * (elliptic_chord(y, semi_span) - 1.0);
  // TEFIND, transcribed. TRSPN(1) = BCROP/2 when there is no TE crank;
  // TWEEP beyond NTREDS is zero (blank COMMON).
  const std::size_t ntrem1 = te_crank_y.size();
  auto trspn = [&](std::size_t i) {  // 1-based
    if (ntrem1 == 0) return i == 1 ? semi_span : 0.0;
    return i <= ntrem1 ? te_crank_y[i - 1] : 0.0;
  };
  auto tw = [&](std::size_t i) { return i <= tweep_rad.size() ? std::tan(tweep_rad[i - 1]) : 0.0; };
  if (y <= trspn(1)) return y * tw(1);
  for (std::size_t mot = 2; mot <= 10; ++mot) {
    const std::size_t motm1 = mot - 1;
    const double ykrank = mot <= ntrem1 ? trspn(mot) : span;
    if (y <= ykrank && y > trspn(motm1)) {
      double extra = 0.0;
      for (std::size_t moe = 1; moe <= motm1; ++moe) {
        if (moe == 1)
          extra = trspn(1) * tw(1);
        else
          extra = extra + (trspn(moe) - trspn(moe - 1)) * tw(moe);
      }
      return extra + (y - trspn(motm1)) * tw(mot);
    }
  }
  return piecewise(y, te_crank_y, te_slopes(tweep_rad));
}

namespace {
// trapezoid and elliptic: span and chords given, the edges closed forms.
PlanformGeometry make_closed_form(const Planform& p) {
  PlanformGeometry g;
  g.shape = p.shape;
  const double scale = 1.0 / p.root_chord;
  g.dihedral_rad = p.dihedral_deg * kDeg;
  g.span = p.span * scale;
  g.semi_span = 0.5 * g.span;
  if (!(g.semi_span > 0.0) || !std::isfinite(g.semi_span))
    throw std::invalid_argument("planform.span: must be finite and > 0");
  if (p.shape == PlanformKind::trapezoid) {
    const double lam = p.leading_edge_sweep_deg.empty() ? 0.0 : p.leading_edge_sweep_deg.front();
    g.le_tan = std::tan(lam * kDeg);
    g.sweep_rad = {(90.0 - lam) * kDeg};
    g.tip_chord = p.tip_chord * scale;
    if (!(g.tip_chord >= 0.0) || !std::isfinite(g.tip_chord))
      throw std::invalid_argument("planform.tip_chord: must be finite and >= 0");
    g.area = g.semi_span * (1.0 + g.tip_chord);  // two trapezoids of height s
  } else {
    g.sweep_rad = {0.5 * std::numbers::pi};
    g.tip_chord = 0.0;
    g.area = 0.25 * std::numbers::pi * g.span;  // pi b c_r / 4
  }
  g.aspect_ratio = g.span * g.span / g.area;
  g.mean_chord = g.area / g.span;
  return g;
}
}  // namespace

PlanformGeometry make_planform(const Planform& p, const Model& m) {
  if (p.shape != PlanformKind::delta) return make_closed_form(p);
  PlanformGeometry g;
  const double scale = 1.0 / p.root_chord;
  for (double lam : p.leading_edge_sweep_deg) g.sweep_rad.push_back((90.0 - lam) * kDeg);
  for (double y : p.leading_edge_crank_y) g.le_crank_y.push_back(y * scale);
  for (double t : p.trailing_edge_sweep_deg) g.tweep_rad.push_back(t * kDeg);
  for (double y : p.trailing_edge_crank_y) g.te_crank_y.push_back(y * scale);
  g.tip_chord = p.tip_chord * scale;
  g.dihedral_rad = p.dihedral_deg * kDeg;
  g.cranks_used = m.leading_edge_cranks_used;

  const std::size_t leeds = g.sweep_rad.size();
  // GEOM loop 500: virtual root chords CO(i) and crank area corrections ADAR(i).
  std::vector<double> co{1.0};
  std::vector<double> adar;
  for (std::size_t i = 0; i + 1 < leeds; ++i) {
    const double k = 1.0 / std::tan(g.sweep_rad[i]) - 1.0 / std::tan(g.sweep_rad[i + 1]);
    adar.push_back(k * g.le_crank_y[i] * g.le_crank_y[i]);
    co.push_back(co[i] - k * g.le_crank_y[i]);
  }
  const double tan_last = std::tan(g.sweep_rad[leeds - 1]);
  auto semi_for = [&](double cn) {
    const double btri = 2.0 * (co[leeds - 1] + cn) * tan_last;
    const double ycut = g.tip_chord * tan_last;
    return btri / 2.0 - ycut;
  };
  auto te_true = [&](double y) { return piecewise(y, g.te_crank_y, te_slopes(g.tweep_rad)); };

  double cn = 0.0;
  if (p.notch_chord) {
    cn = *p.notch_chord * scale;
  } else {
    // Fixed point of CN = TE offset at the tip (contraction while
    // tan(SWEEP) tan(TWEEP) < 1, i.e. the TE is less swept than the LE).
    for (int it = 0; it < 200; ++it) {
      const double next = te_true(semi_for(cn));
      if (std::fabs(next - cn) <= 1e-15 * (1.0 + std::fabs(cn))) {
        cn = next;
        break;
      }
      cn = next;
    }
  }
  g.notch_chord = cn;
  g.semi_span = semi_for(cn);
  g.span = 2.0 * g.semi_span;
  if (!(g.semi_span > 0.0) || !std::isfinite(g.semi_span))
    throw std::invalid_argument("planform: the leading edge never reaches the tip (span <= 0)");
  for (double y : g.le_crank_y)
    if (!(y < g.semi_span))
      throw std::invalid_argument("planform.leading_edge_crank_y: crank outboard of the tip (semi-span " +
                                  std::to_string(g.semi_span * p.root_chord) + ")");
  for (double y : g.te_crank_y)
    if (!(y < g.semi_span))
      throw std::invalid_argument("planform.trailing_edge_crank_y: crank outboard of the tip (semi-span " +
                                  std::to_string(g.semi_span * p.root_chord) + ")");
  if (p.notch_chord && std::fabs(te_true(g.semi_span) - cn) > 1e-6)
    throw std::invalid_argument(
        "planform.notch_chord: inconsistent with trailing_edge_sweep_deg (tip TE offset " +
        std::to_string(te_true(g.semi_span) / scale) + "); omit it to derive it");

  if (g.te_crank_y.empty()) {
    // GEOM: AIREA = 2*(AIRTRI - AIRNOT - AIRCUT) + sum ADAR.
    const double btri = 2.0 * (co[leeds - 1] + cn) * tan_last;
    const double ycut = g.tip_chord * tan_last;
    const double aircut = 0.5 * g.tip_chord * ycut;
    const double airnot = 0.5 * cn * (g.span / 2.0);
    const double airtri = 0.5 * (co[leeds - 1] + cn) * (btri / 2.0);
    g.area = 2.0 * (airtri - airnot - aircut);
    for (double a : adar) g.area = g.area + a;
  } else {
    // TE cranks: exact trapezoidal integration of the piecewise-linear
    // chord (the listing's loop 600 is not reproduced; see docs).
    std::vector<double> br{0.0};
    for (double y : g.le_crank_y) br.push_back(y);
    for (double y : g.te_crank_y) br.push_back(y);
    br.push_back(g.semi_span);
    std::sort(br.begin(), br.end());
    double half = 0.0;
    for (std::size_t i = 1; i < br.size(); ++i) {
      auto chord = [&](double y) { return 1.0 + te_true(y) - g.true_x_leading_edge(y); };
      half += 0.5 * (chord(br[i - 1]) + chord(br[i])) * (br[i] - br[i - 1]);
    }
    g.area = 2.0 * half;
  }
  g.aspect_ratio = g.span * g.span / g.area;
  g.mean_chord = g.area / g.span;
  return g;
}

}  // namespace vlmfig
