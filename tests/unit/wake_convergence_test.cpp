// Reference relaxed wake (issue 4, tests rebuilt in issue 13): converges
// within the iteration cap at high alpha and low height, and what it returns
// is a force-free wake, checked independently of the relaxation's own
// residual.
//
// Why not "residual < tolerance" and "every node above the ground": the
// first is the definition of `converged` (wake.cpp), the second is what the
// ground safeguard enforces (a node is held at half the height of its
// upstream neighbour), so neither can fail. Instead the velocity at every
// returned wake station is computed afresh from the returned lattice, wake
// and circulation (influence.hpp's station velocities with the vortex core
// the model uses, plus the free stream) and each returned segment must lie
// along the velocity at its upstream end. A node the safeguard held off the
// ground cannot (its segment was bent away from the velocity) and neither
// can a wake stopped by the cap before it was force-free.
//
// Tolerance of that angle: the relaxation stops when no segment turned by
// more than tolerance_deg in the last pass (full steps, TraceOptions
// relaxation 1), and the returned geometry is the one after that pass,
// while the circulation is from the solve before it. The segment therefore
// lies along the velocity of the geometry before the last move to within
// tolerance_deg, and the velocity at the returned geometry differs from it
// by the effect of the last move, itself bounded by one more tolerance_deg
// of turn per segment: 2 x tolerance_deg.
// Also: the ground safeguard held no node (wake.ground_safeguard_nodes = 0
// at every converged point; a held node is a wake that is not force-free).
#include <cmath>
#include <limits>
#include <numbers>

#include "test_util.hpp"
#include "vlmfig/analysis.hpp"
#include "vlmfig/images.hpp"
#include "vlmfig/influence.hpp"
#include "vlmfig/kernels.hpp"
#include "wake_alignment.hpp"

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
                                       << s.wake_record.iterations << " solves (cap " << *c.wake.max_iterations << ")";
  EXPECT_EQ(s.wake_record.ground_safeguard_nodes, 0) << where << ": the ground safeguard held nodes";
  EXPECT_TRUE(std::isfinite(s.loads.CL)) << where;
  const double tol = 2.0 * c.wake.tolerance_deg;  // see the top of the file
  const double worst = vlmfig::test::worst_alignment_deg(c, op, s);
  std::printf("%s: %d solves, worst segment-velocity angle %.4g deg (tol %.3g, margin %.3g)\n", where.c_str(),
              s.wake_record.iterations, worst, tol, tol - worst);
  EXPECT_LE(worst, tol) << where << ": the returned wake is not force-free (a segment " << worst
                        << " deg off the local velocity, tol " << tol << " = 2 x tolerance_deg, margin " << tol - worst
                        << "): the ground safeguard held a node, or the relaxation stopped early";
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
  // Issue 4: without the vortex core the wake-on-wake induction is
  // near-singular and the relaxation does not converge at a low height and
  // high alpha; with it, it does, within the same cap. Both halves must
  // hold: a run without the core that converges within the cap would mean
  // the core is not what makes it converge (and the switch's reason in
  // docs/variants.md would be wrong).
  Case c = delta(12, 30.0, 0.1);  // the cap of 40 solves of the other tests
  const PointSolution with = solve_point(c, operating_points(c).at(0));
  c.model.wake_vortex_core = false;
  const PointSolution without = solve_point(c, operating_points(c).at(0));
  std::printf("with core: converged %d after %d solves (residual %.3g deg); without: converged %d after %d (%.3g deg)\n",
              with.wake_record.converged, with.wake_record.iterations, with.wake_record.residual_deg,
              without.wake_record.converged, without.wake_record.iterations, without.wake_record.residual_deg);
  EXPECT_TRUE(with.wake_record.converged) << "with the core, residual " << with.wake_record.residual_deg << " deg";
  EXPECT_FALSE(without.wake_record.converged)
      << "without the core the wake converged within " << *c.wake.max_iterations << " solves (residual "
      << without.wake_record.residual_deg << " deg): the core is not what makes it converge here";
}
