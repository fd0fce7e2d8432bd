// Independent check that a returned relaxed wake is force-free (issue 13):
// the velocity at every wake station is recomputed from the returned
// lattice, wake and circulation (station velocities with the model's vortex
// core, plus the free stream), and the largest angle between a returned
// segment and the velocity at its upstream end is returned (deg). A node
// the ground safeguard held, or a wake the cap stopped early, shows up as a
// large angle; tests/unit/wake_convergence_test.cpp derives the tolerance.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "vlmfig/analysis.hpp"
#include "vlmfig/images.hpp"
#include "vlmfig/influence.hpp"
#include "vlmfig/kernels.hpp"

namespace vlmfig::test {

inline double worst_alignment_deg(const Case& c, const OperatingPoint& op, const PointSolution& s) {
  const double a = op.alpha_deg * std::numbers::pi / 180.0;
  ImageSet img;
  if (op.height_over_span)
    img.ground = make_ground_plane(*op.height_over_span * s.planform.span, a, c.model.exact_ground_image);
  const WakeClosure closure{c.model.wake_semi_infinite, {std::cos(a), 0.0, std::sin(a)}};
  const double core = c.model.wake_vortex_core ? kWakeCoreRadius : 0.0;
  const StationVelocities v =
      station_velocities_fast(s.lattice, s.wake, img, s.gamma, c.model.wake_velocity_all_bound_vortices, closure, core);
  const Vec3 vinf{std::cos(a), 0.0, std::sin(a)};
  const int nspan = s.lattice.nspan;
  double worst = 0.0;
  for (int j = 0; j <= nspan; ++j) {
    const WakeLine& line = j < nspan ? s.wake.left[static_cast<std::size_t>(j)]
                                     : s.wake.right[static_cast<std::size_t>(nspan - 1)];
    for (std::size_t k = 0; k < line.nodes.size(); ++k) {
      const Vec3 from = k == 0 ? line.te : line.nodes[k - 1];
      const Vec3 seg = line.nodes[k] - from;
      const Vec3 vel = vinf + v[static_cast<std::size_t>(j)][k];
      const double c0 = dot(seg, vel) / std::sqrt(dot(seg, seg) * dot(vel, vel));
      worst = std::max(worst, std::acos(std::clamp(c0, -1.0, 1.0)) * 180.0 / std::numbers::pi);
    }
  }
  return worst;
}


}  // namespace vlmfig::test
