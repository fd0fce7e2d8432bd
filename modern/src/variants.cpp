// variants.cpp - see variants.hpp.
#include "vlmfig/variants.hpp"

#include <cstdio>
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
    const Loads l = solve_point(c, operating_points(c).at(0)).loads;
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
    m.*(s.member) = false;
    t += "| reference, `" + std::string(s.key) + " = false` |" + cells(m) + "\n";
  }
  t += "| **legacy** (1990 program) |" + cells(model_preset(Variant::legacy)) + "\n";
  return t;
}

}  // namespace vlmfig
