// Results do not depend on the thread count (parallel.hpp): every parallel
// loop writes disjoint outputs, every sum runs in a fixed order, and the
// dense LU's blocking does not depend on the thread count for these sizes.
#include "test_util.hpp"
#include "vlmfig/analysis.hpp"
#include "vlmfig/parallel.hpp"

using namespace vlmfig;

namespace {
Case relaxed_case(Variant v) {
  Case c;
  c.planform.leading_edge_sweep_deg = {70.0};
  c.lattice.chordwise = 8;
  c.lattice.spanwise = 8;
  c.wake.nodes = 16;
  c.wake.node_spacing = 0.125;
  c.wake.max_iterations = 6;
  c.flight.alpha_deg = {15.0};
  c.flight.height_over_span = {0.3};
  c.model = model_preset(v);
  return c;
}

void expect_bitwise_equal(const PointSolution& a, const PointSolution& b) {
  ASSERT_EQ(a.gamma.size(), b.gamma.size());
  for (Eigen::Index i = 0; i < a.gamma.size(); ++i) EXPECT_EQ(a.gamma(i), b.gamma(i)) << i;
  EXPECT_EQ(a.loads.CL, b.loads.CL);
  EXPECT_EQ(a.loads.CM, b.loads.CM);
  EXPECT_EQ(a.loads.Kv, b.loads.Kv);
  EXPECT_EQ(a.wake_record.residual_deg, b.wake_record.residual_deg);
  EXPECT_EQ(a.wake_record.iterations, b.wake_record.iterations);
  for (std::size_t i = 0; i < a.wake.left.size(); ++i)
    for (std::size_t k = 0; k < a.wake.left[i].nodes.size(); ++k) {
      EXPECT_EQ(a.wake.left[i].nodes[k].x, b.wake.left[i].nodes[k].x);
      EXPECT_EQ(a.wake.left[i].nodes[k].z, b.wake.left[i].nodes[k].z);
    }
}
}  // namespace

TEST(Threads, OneAndTwoThreadsGiveIdenticalBits) {
  const int before = thread_count();
  for (Variant v : {Variant::reference, Variant::legacy}) {
    const Case c = relaxed_case(v);
    const OperatingPoint op = operating_points(c).at(0);
    set_thread_count(1);
    ASSERT_EQ(thread_count(), 1);
    const PointSolution one = solve_point(c, op);
    set_thread_count(2);
    const PointSolution two = solve_point(c, op);
    expect_bitwise_equal(one, two);
  }
  // A larger flat case: the LU is blocked (N = 900 > Eigen's block size).
  Case flat = relaxed_case(Variant::reference);
  flat.lattice.chordwise = flat.lattice.spanwise = 30;
  flat.wake.model = WakeModel::flat;
  const OperatingPoint op = operating_points(flat).at(0);
  set_thread_count(1);
  const PointSolution one = solve_point(flat, op);
  set_thread_count(2);
  const PointSolution two = solve_point(flat, op);
  expect_bitwise_equal(one, two);
  set_thread_count(before);
}
