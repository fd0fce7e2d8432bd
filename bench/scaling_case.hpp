// The case of the scaling table (bench/cases/ge10.toml, ge20.toml, ge40.toml
// and the flat*.toml cases): the 70 deg delta at alpha 15 deg, h/b 0.3,
// an n x n lattice, 2n wake nodes at 1/n root chords. Shared by the
// benchmarks and by the unit tests that check claims made on these cases
// (the treecode's error bound, the performance paths' equivalences).
#pragma once

#include <optional>

#include "vlmfig/case.hpp"

namespace vlmfig::bench {

inline Case scaling_delta_case(int n, WakeModel model, int max_iterations,
                               std::optional<double> height_over_span = 0.3) {
  Case c;
  c.planform.leading_edge_sweep_deg = {70.0};
  c.lattice.chordwise = n;
  c.lattice.spanwise = n;
  c.wake.model = model;
  c.wake.nodes = 2 * n;
  c.wake.node_spacing = 1.0 / n;
  c.wake.max_iterations = max_iterations;
  c.flight.alpha_deg = {15.0};
  if (height_over_span) c.flight.height_over_span = {*height_over_span};
  return c;
}

}  // namespace vlmfig::bench
