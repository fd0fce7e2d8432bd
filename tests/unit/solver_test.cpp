// Dense solver: known answer, singular and ill-conditioned matrices.
#include "vlmfig/solver.hpp"

#include <limits>

#include "test_util.hpp"

using namespace vlmfig;

TEST(Solver, KnownAnswer) {
  Eigen::MatrixXd a(3, 3);
  a << 4, -1, 0.5, 2, 5, -1, 0.3, 1, 3;
  const Eigen::VectorXd x0 = Eigen::Vector3d(1.0, -2.0, 0.25);
  const Eigen::VectorXd b = a * x0;
  DenseSolver s;
  ASSERT_TRUE(s.factorize(a).ok);
  Eigen::VectorXd x;
  ASSERT_TRUE(s.solve(b, x).ok);
  // Well-conditioned 3x3: error is a few eps times the condition number.
  const double tol = 100 * std::numeric_limits<double>::epsilon();
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(x(i), x0(i), tol);
}

TEST(Solver, SingularIsAnErrorNotNaN) {
  Eigen::MatrixXd a(2, 2);
  a << 1, 2, 2, 4;
  DenseSolver s;
  const SolveStatus st = s.factorize(a);
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("singular"), std::string::npos);
  Eigen::VectorXd x;
  EXPECT_FALSE(s.solve(Eigen::Vector2d(1, 1), x).ok);
}

TEST(Solver, IllConditionedIsRejected) {
  Eigen::MatrixXd a(2, 2);
  a << 1, 1, 1, 1 + 1e-16 * 4;
  DenseSolver s;
  const SolveStatus st = s.factorize(a);
  EXPECT_FALSE(st.ok);
  EXPECT_FALSE(st.message.empty());
}
