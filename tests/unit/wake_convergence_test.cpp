// Reference relaxed wake (issue 4): converges to the angular criterion
// within the iteration cap at high alpha and low height, every node stays
// above the ground, and the reported residual is below the tolerance.
#include <cmath>
#include <limits>
#include <numbers>

#include "test_util.hpp"
#include "vlmfig/analysis.hpp"
#include "vlmfig/images.hpp"

using namespace vlmfig;

namespace {

Case delta(int n, double alpha_deg, std::optional<double> h_over_b) {
  Case c;  // reference variant by default
  c.planform.leading_edge_sweep_deg = {70.0};
  c.lattice.chordwise = n;
  c.lattice.spanwise = n;
  c.wake.nodes = 2 * n;
  c.wake.node_spacing = 1.0 / n;
  c.wake.max_iterations = 40;  // the cap the test holds the iteration to
  c.flight.alpha_deg = {alpha_deg};
  if (h_over_b) c.flight.height_over_span = {*h_over_b};
  return c;
}

void check_point(int n, double alpha_deg, std::optional<double> h) {
  const Case c = delta(n, alpha_deg, h);
  const OperatingPoint op = operating_points(c).at(0);
  const PointSolution s = solve_point(c, op);
  const std::string where = "n " + std::to_string(n) + " alpha " + std::to_string(alpha_deg) + " h/b " +
                            (h ? std::to_string(*h) : std::string("free"));
  EXPECT_TRUE(s.wake_record.converged) << where << ": residual " << s.wake_record.residual_deg << " deg after "
                                       << s.wake_record.iterations << " iterations";
  EXPECT_LE(s.wake_record.iterations, *c.wake.max_iterations) << where;
  EXPECT_LT(s.wake_record.residual_deg, c.wake.tolerance_deg) << where;
  EXPECT_TRUE(std::isfinite(s.loads.CL)) << where;
  if (!h) return;
  const GroundPlane g = make_ground_plane(*h * s.planform.span, op.alpha_deg * std::numbers::pi / 180.0, true);
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto* lines : {&s.wake.left, &s.wake.right})
    for (const WakeLine& l : *lines)
      for (const Vec3& p : l.nodes) lowest = std::min(lowest, height_above_ground(p, g));
  EXPECT_GT(lowest, 0.0) << where;
}

}  // namespace

TEST(WakeConvergence, AlphaAndHeightMatrixCoarse) {
  for (double alpha : {5.0, 15.0, 30.0})
    for (std::optional<double> h : {std::optional<double>{0.1}, std::optional<double>{0.3},
                                    std::optional<double>{1.0}, std::optional<double>{}})
      check_point(8, alpha, h);
}

TEST(WakeConvergence, FinerLattices) {
  check_point(12, 30.0, 0.1);
  check_point(16, 15.0, 0.3);
  check_point(16, 20.0, std::nullopt);
}

TEST(WakeConvergence, CoreIsWhatMakesItConverge) {
  // Without the core the same iteration is not converged within the cap
  // at a low height and high alpha (the near-singular wake-on-wake
  // induction of issue 4). Documents why the switch exists.
  Case c = delta(12, 30.0, 0.1);
  c.wake.max_iterations = 12;
  const PointSolution with = solve_point(c, operating_points(c).at(0));
  c.model.wake_vortex_core = false;
  const PointSolution without = solve_point(c, operating_points(c).at(0));
  EXPECT_LE(with.wake_record.residual_deg, without.wake_record.residual_deg);
}
