// case.cpp - validation in one place; every message names its key.
#include "vlmfig/case.hpp"

#include "vlmfig/surface.hpp"

#include <cmath>
#include <unistd.h>
#include <sstream>

namespace vlmfig {

namespace {
bool finite(double v) { return std::isfinite(v); }

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && size > 0 ? static_cast<double>(pages) * static_cast<double>(size) : 0.0;
}

std::string idx(const std::string& key, std::size_t i) {
  return key + "[" + std::to_string(i) + "]";
}
}  // namespace

std::vector<ValidationIssue> validate(const Case& c) {
  std::vector<ValidationIssue> out;
  auto bad = [&](std::string key, std::string msg) { out.push_back({std::move(key), std::move(msg)}); };
  const Planform& p = c.planform;
  for (auto& [key, msg] : surface_issues(c.surface)) bad(key, msg);

  if (!(p.root_chord > 0.0) || !finite(p.root_chord)) bad("planform.root_chord", "must be > 0");
  if (p.leading_edge_sweep_deg.empty() || p.leading_edge_sweep_deg.size() > 10)
    bad("planform.leading_edge_sweep_deg", "needs 1 to 10 values (up to 9 cranks)");
  for (std::size_t i = 0; i < p.leading_edge_sweep_deg.size(); ++i) {
    const double s = p.leading_edge_sweep_deg[i];
    if (!finite(s) || !(s > 0.0 && s < 90.0))
      bad(idx("planform.leading_edge_sweep_deg", i), "must be in (0, 90) degrees");
  }
  if (p.leading_edge_crank_y.size() + 1 != p.leading_edge_sweep_deg.size())
    bad("planform.leading_edge_crank_y", "needs one station per crank (len(leading_edge_sweep_deg) - 1)");
  for (std::size_t i = 0; i < p.leading_edge_crank_y.size(); ++i) {
    const double y = p.leading_edge_crank_y[i];
    if (!finite(y) || !(y > 0.0) || (i > 0 && !(y > p.leading_edge_crank_y[i - 1])))
      bad(idx("planform.leading_edge_crank_y", i), "must be positive and increasing");
  }
  if (p.trailing_edge_sweep_deg.empty() || p.trailing_edge_sweep_deg.size() > 10)
    bad("planform.trailing_edge_sweep_deg", "needs 1 to 10 values");
  for (std::size_t i = 0; i < p.trailing_edge_sweep_deg.size(); ++i) {
    const double s = p.trailing_edge_sweep_deg[i];
    if (!finite(s) || !(s > -90.0 && s < 90.0))
      bad(idx("planform.trailing_edge_sweep_deg", i), "must be in (-90, 90) degrees");
  }
  if (p.trailing_edge_crank_y.size() + 1 != p.trailing_edge_sweep_deg.size())
    bad("planform.trailing_edge_crank_y", "needs one station per crank (len(trailing_edge_sweep_deg) - 1)");
  for (std::size_t i = 0; i < p.trailing_edge_crank_y.size(); ++i) {
    const double y = p.trailing_edge_crank_y[i];
    if (!finite(y) || !(y > 0.0) || (i > 0 && !(y > p.trailing_edge_crank_y[i - 1])))
      bad(idx("planform.trailing_edge_crank_y", i), "must be positive and increasing");
  }
  if (!finite(p.tip_chord) || p.tip_chord < 0.0 || !(p.tip_chord < p.root_chord))
    bad("planform.tip_chord", "must be in [0, root_chord)");
  if (p.notch_chord && !finite(*p.notch_chord)) bad("planform.notch_chord", "must be finite");
  if (!finite(p.dihedral_deg) || std::fabs(p.dihedral_deg) >= 90.0)
    bad("planform.dihedral_deg", "must be in (-90, 90) degrees");

  if (c.lattice.chordwise < 1) bad("lattice.chordwise", "must be >= 1");
  if (c.lattice.spanwise < 1) bad("lattice.spanwise", "must be >= 1");
  if (c.lattice.chordwise >= 1 && c.lattice.spanwise >= 1) {
    // Refuse before allocating: the dense influence matrix, its LU factors and
    // the kept wing-on-wing block are three N x N doubles.
    const double n = static_cast<double>(c.lattice.chordwise) * static_cast<double>(c.lattice.spanwise);
    const double need = 3.0 * 8.0 * n * n;
    const double have = physical_memory_bytes();
    if (have > 0.0 && need > 0.8 * have) {
      std::ostringstream m;
      m.precision(3);
      m << "chordwise x spanwise = " << n << " panels needs about " << need / 1073741824.0
        << " GiB for the influence matrices (3 N^2 doubles); this machine has " << have / 1073741824.0
        << " GiB: use a coarser lattice";
      bad("lattice.chordwise", m.str());
    }
  }

  if (c.wake.nodes < 1) bad("wake.nodes", "must be >= 1");
  if (!(c.wake.node_spacing > 0.0) || !finite(c.wake.node_spacing))
    bad("wake.node_spacing", "must be > 0");
  if (!(c.wake.tolerance_deg > 0.0) || !finite(c.wake.tolerance_deg))
    bad("wake.tolerance_deg", "must be > 0");
  if (c.wake.max_iterations < 1) bad("wake.max_iterations", "must be >= 1");

  if (c.flight.alpha_deg.empty()) bad("flight.alpha_deg", "needs at least one value");
  for (std::size_t i = 0; i < c.flight.alpha_deg.size(); ++i) {
    const double a = c.flight.alpha_deg[i];
    // The suction analogy divides by sin(alpha) (Kp, Kv) and the ground
    // image by sin(alpha) (SECDIS): alpha = 0 is outside the 1990 method.
    // model.zero_alpha_limits (Q2) removes both divisions; the wing must
    // still be above the ground (alpha >= 0 with the height at the root TE).
    const bool zero_ok = c.model.zero_alpha_limits;
    const bool ground_zero_ok = zero_ok && c.model.exact_ground_image;
    if (!finite(a) || !(std::fabs(a) < 90.0))
      bad(idx("flight.alpha_deg", i), "must be finite with |alpha| < 90 degrees");
    else if (a == 0.0 && !zero_ok)
      bad(idx("flight.alpha_deg", i),
          "must be nonzero in the legacy variant (the 1990 Kp, Kv divide by sin alpha; the reference variant takes 0)");
    else if (!c.flight.height_over_span.empty() && !(a > 0.0) && !(a == 0.0 && ground_zero_ok))
      bad(idx("flight.alpha_deg", i), ground_zero_ok ? "must be >= 0 in ground effect (the apex must stay above the ground)"
                                                     : "must be > 0 in ground effect (the ground image divides h by sin alpha)");
  }
  for (std::size_t i = 0; i < c.flight.height_over_span.size(); ++i) {
    const double h = c.flight.height_over_span[i];
    if (!finite(h) || !(h > 0.0)) bad(idx("flight.height_over_span", i), "must be > 0");
  }
  if (!finite(c.reference.moment_x)) bad("reference.moment_x", "must be finite");
  if (c.reference.chord && !(*c.reference.chord > 0.0)) bad("reference.chord", "must be > 0");

  if (!(c.derivatives.alpha_step_deg > 0.0)) bad("derivatives.alpha_step_deg", "must be > 0");
  if (!(c.derivatives.flap_step_deg > 0.0)) bad("derivatives.flap_step_deg", "must be > 0");
  if (c.derivatives.flaps && c.flaps.empty()) bad("derivatives.flaps", "requested but the case has no [[flaps]]");

  for (std::size_t f = 0; f < c.flaps.size(); ++f) {
    const Flap& fl = c.flaps[f];
    const std::string key = "flaps[" + std::to_string(f) + "]";
    const auto& h = fl.hinge;
    for (const auto& pt : h)
      for (double v : pt)
        if (!finite(v)) bad(key + ".hinge", "coordinates must be finite");
    if (h[0][1] < 0.0 || !(h[1][1] > h[0][1]))
      bad(key + ".hinge", "needs inboard point first with 0 <= y1 < y2");
    if (fl.edge == FlapEdge::leading && !(h[1][0] > h[0][0]))
      bad(key + ".hinge", "leading-edge hinge must be swept back (x2 > x1): the listing divides by tan of its sweep");
    if (fl.deflection_deg.empty()) bad(key + ".deflection_deg", "needs at least one value");
    for (double d : fl.deflection_deg)
      if (!finite(d) || std::fabs(d) >= 90.0) bad(key + ".deflection_deg", "must be in (-90, 90) degrees");
  }

  for (const auto& s : model_switches())
    if (c.model.*(s.member) && !s.implemented_when_true)
      bad("model." + std::string(s.key), "true is not yet implemented");
  return out;
}

std::vector<OperatingPoint> operating_points(const Case& c) {
  std::vector<std::vector<double>> defl;
  for (const auto& f : c.flaps) defl.push_back(f.deflection_deg);
  std::vector<std::vector<double>> combos{{}};
  for (const auto& d : defl) {
    std::vector<std::vector<double>> next;
    for (const auto& base : combos)
      for (double v : d) {
        auto b = base;
        b.push_back(v);
        next.push_back(std::move(b));
      }
    combos = std::move(next);
  }
  std::vector<std::optional<double>> heights;
  if (c.flight.height_over_span.empty()) heights.push_back(std::nullopt);
  for (double h : c.flight.height_over_span) heights.push_back(h);
  std::vector<OperatingPoint> out;
  for (const auto& d : combos)
    for (const auto& h : heights)
      for (double a : c.flight.alpha_deg) out.push_back({a, h, d});
  return out;
}

}  // namespace vlmfig
