// variants.cpp - see variants.hpp.
#include "vlmfig/variants.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <vector>

#include "vlmfig/analysis.hpp"

namespace vlmfig {

namespace {

// The listed case of DATA.FOR / PANEL.FOR (examples/listed_1990.toml) with
// the given model.
Case listed_case(const Model& m) {
  Case c;
  c.title = "listed";
  c.planform.dihedral_deg = -0.1;
  c.flight.alpha_deg = {24.0};
  c.flight.height_over_span = {0.1};
  c.reference.chord = 1.0;
  Flap f;
  f.edge = FlapEdge::trailing;
  f.hinge = {{{0.88, 0.0}, {0.88, 0.3203}}};
  f.deflection_deg = {8.5};
  c.flaps.push_back(f);
  c.model = m;
  return c;
}

Case free_air_case(const Model& m, double alpha_deg) {
  Case c;
  c.title = "free air";
  c.flight.alpha_deg = {alpha_deg};
  c.model = m;
  return c;
}

std::string cells(const Model& m) {
  std::string out;
  for (int k = 0; k < 3; ++k) {
    const Case c = k == 0 ? listed_case(m) : free_air_case(m, k == 1 ? 10.0 : 24.0);
    const PointSolution ps = solve_point(c, operating_points(c).at(0));
    const Loads& l = ps.loads;
    // A reference relaxed wake that did not converge within the cap has no
    // defined answer: its digits depend on round-off (the reference kernels'
    // arithmetic differs between builds), so the table says so instead of
    // printing them. The legacy rows keep the 1990 program's truncated
    // results (its arithmetic is reproduced bit for bit).
    if (m.variant == Variant::reference && ps.wake_record.model == WakeModel::relaxed && !ps.wake_record.converged) {
      out += " n.c. | n.c. | n.c. | n.c. |";
      continue;
    }
    char buf[128];
    std::snprintf(buf, sizeof buf, " %.4f | %.4f | %.3f | %.3f |", l.CL, l.CM, l.Kp, l.Kv);
    out += buf;
  }
  return out;
}

}  // namespace

std::string variant_effect_table() {
  std::string t;
  t += "| model | listed CL | CM | Kp | Kv | free air 10 deg CL | CM | Kp | Kv | free air 24 deg CL | CM | Kp | Kv |\n";
  t += "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  const Model ref = model_preset(Variant::reference);
  t += "| **reference** (all corrections) |" + cells(ref) + "\n";
  for (const ModelSwitch& s : model_switches()) {
    if (!s.implemented_when_true) continue;
    Model m = ref;
    m.*(s.member) = !(ref.*(s.member));
    t += "| reference, `" + std::string(s.key) + (m.*(s.member) ? " = true` |" : " = false` |") + cells(m) + "\n";
  }
  t += "| **legacy** (1990 program) |" + cells(model_preset(Variant::legacy)) + "\n";
  return t;
}

std::string wake_sensitivity_table() {
  struct Setting {
    const char* what;
    double core, spacing, length;
  };
  const Setting base{"baseline (reference defaults)", 0.05, 0.1, 1.0};
  const std::vector<Setting> rows{base,
                                  {"core radius 0.025", 0.025, 0.1, 1.0},
                                  {"core radius 0.1", 0.1, 0.1, 1.0},
                                  {"node spacing 0.05", 0.05, 0.05, 1.0},
                                  {"node spacing 0.2 (the listing's)", 0.05, 0.2, 2.0},
                                  {"wake length 0.5", 0.05, 0.1, 0.5},
                                  {"wake length 2", 0.05, 0.1, 2.0}};
  std::string t;
  t += "| setting | core | spacing | length | CL_p(0.1)/CL_p(free) - 1 | CL (h/b 0.1) | CM (h/b 0.1) | "
       "iterations (0.1 / free) | converged | residual deg | safeguard nodes |\n";
  t += "|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto run = [](const Setting& s, std::optional<double> h, bool flat) {
    Case c;
    c.title = "wake sensitivity";
    c.lattice = {20, 20, Spacing::cosine};
    c.wake.model = flat ? WakeModel::flat : WakeModel::relaxed;
    c.wake.core_radius = s.core;
    c.wake.node_spacing = s.spacing;
    c.wake.nodes = static_cast<int>(std::lround(s.length / s.spacing));
    c.flight.alpha_deg = {20.0};
    if (h) c.flight.height_over_span = {*h};
    return solve_point(c, operating_points(c).at(0));
  };
  {
    const PointSolution g = run(base, 0.1, true), f = run(base, std::nullopt, true);
    char buf[256];
    std::snprintf(buf, sizeof buf, "| flat wake (for comparison) | - | 0.1 | 1 | %.4f | %.4f | %.4f | - | - | - | - |\n",
                  g.loads.CL_potential / f.loads.CL_potential - 1.0, g.loads.CL, g.loads.CM);
    t += buf;
  }
  for (const Setting& s : rows) {
    const PointSolution g = run(s, 0.1, false), f = run(s, std::nullopt, false);
    char buf[320];
    std::snprintf(buf, sizeof buf, "| %s | %.3g | %.3g | %.3g | %.4f | %.4f | %.4f | %d / %d | %s / %s | %.2g / %.2g | %d |\n",
                  s.what, s.core, s.spacing, s.length, g.loads.CL_potential / f.loads.CL_potential - 1.0, g.loads.CL,
                  g.loads.CM, g.wake_record.iterations, f.wake_record.iterations, g.wake_record.converged ? "yes" : "NO",
                  f.wake_record.converged ? "yes" : "NO", g.wake_record.residual_deg, f.wake_record.residual_deg,
                  g.wake_record.ground_safeguard_nodes);
    t += buf;
  }
  return t;
}

}  // namespace vlmfig
