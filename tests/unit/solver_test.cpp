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

// ---- The two LU back-ends (solver.hpp) ------------------------------------

namespace {
// An n x n matrix with a known, moderate condition: the 1-D Laplacian
// (tridiagonal 2, -1) plus a dense, unsymmetric, deterministic part of norm
// ~0.5, so that partial pivoting and the blocked updates are exercised.
Eigen::MatrixXd test_matrix(int n) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    a(i, i) = 2.0;
    if (i > 0) a(i, i - 1) = -1.0;
    if (i + 1 < n) a(i, i + 1) = -1.0;
    for (int j = 0; j < n; ++j) a(i, j) += 0.5 * std::sin(1.0 + 0.37 * i + 0.71 * j * j) / n;
  }
  return a;
}

// 1-norm reciprocal condition number from the explicit inverse.
double exact_rcond(const Eigen::MatrixXd& a) {
  const Eigen::MatrixXd inv = a.fullPivLu().inverse();
  return 1.0 / (a.cwiseAbs().colwise().sum().maxCoeff() * inv.cwiseAbs().colwise().sum().maxCoeff());
}
}  // namespace

class SolverBackends : public ::testing::TestWithParam<LuBackend> {
 protected:
  void SetUp() override {
    if (GetParam() == LuBackend::lapack && !lapack_lu_available()) GTEST_SKIP() << "built without LAPACK";
  }
};

TEST_P(SolverBackends, KnownAnswerEquilibratedOrNot) {
  for (const bool eq : {false, true}) {
    const Eigen::MatrixXd a = test_matrix(37);
    Eigen::VectorXd x0(37);
    for (int i = 0; i < 37; ++i) x0(i) = std::cos(0.3 * i);
    DenseSolver s;
    ASSERT_TRUE(s.factorize(a, eq, GetParam()).ok);
    EXPECT_EQ(s.backend(), GetParam());
    Eigen::VectorXd x;
    ASSERT_TRUE(s.solve(a * x0, x).ok);
    // GEPP forward error <= cond * O(n eps); cond_1 of this matrix ~ 6e2
    // (exact_rcond), n = 37: 1e-11 leaves a margin of ~10 over 6e2*37*eps.
    EXPECT_LT((x - x0).lpNorm<Eigen::Infinity>(), 1e-11) << "equilibrate " << eq;
  }
}

TEST_P(SolverBackends, RcondEstimateBracketsTheExactOne) {
  // Both back-ends estimate ||A^-1||_1 from below (Hager / Higham), so the
  // estimate is >= the exact rcond and, for such matrices, within a small
  // factor of it (Higham, Accuracy and Stability, sec. 15.3: rarely off by
  // more than 3; 10 allowed).
  const Eigen::MatrixXd a = test_matrix(120);
  const double exact = exact_rcond(a);
  DenseSolver s;
  const SolveStatus st = s.factorize(a, false, GetParam());
  ASSERT_TRUE(st.ok);
  EXPECT_GE(st.rcond, exact * (1.0 - 1e-12));
  EXPECT_LE(st.rcond, 10.0 * exact);
}

TEST_P(SolverBackends, SingularAndIllConditionedAreErrors) {
  Eigen::MatrixXd a(2, 2);
  a << 1, 2, 2, 4;
  DenseSolver s;
  SolveStatus st = s.factorize(a, false, GetParam());
  EXPECT_FALSE(st.ok);
  EXPECT_NE(st.message.find("singular"), std::string::npos) << st.message;
  Eigen::VectorXd x;
  EXPECT_FALSE(s.solve(Eigen::Vector2d(1, 1), x).ok);
  a << 1, 1, 1, 1 + 1e-16 * 4;
  st = s.factorize(a, true, GetParam());
  EXPECT_FALSE(st.ok);
  EXPECT_FALSE(st.message.empty());
}

TEST_P(SolverBackends, RefinementReachesTheBackwardErrorTolerance) {
  const Eigen::MatrixXd a = test_matrix(64);
  DenseSolver s;
  ASSERT_TRUE(s.factorize(a, true, GetParam()).ok);
  // A nearby matrix (a later wake iteration): refinement with the old LU.
  Eigen::MatrixXd a2 = a;
  a2.diagonal().array() += 1e-3;
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(64, -1.0, 2.0);
  Eigen::VectorXd x;
  int steps = 0;
  ASSERT_TRUE(s.refine(a2, b, x, steps).ok);
  EXPECT_GT(steps, 0);
  const double eta = (b - a2 * x).lpNorm<Eigen::Infinity>() /
                     (a2.cwiseAbs().rowwise().sum().maxCoeff() * x.lpNorm<Eigen::Infinity>() + b.lpNorm<Eigen::Infinity>());
  EXPECT_LE(eta, DenseSolver::kRefineTolerance);
}

INSTANTIATE_TEST_SUITE_P(Lu, SolverBackends, ::testing::Values(LuBackend::eigen, LuBackend::lapack),
                         [](const auto& info) { return info.param == LuBackend::eigen ? "eigen" : "lapack"; });

TEST(SolverLapack, AgreesWithEigenToRoundOff) {
  if (!lapack_lu_available()) GTEST_SKIP() << "built without LAPACK";
  // n = 700: above OpenBLAS's blocking and threading thresholds, so its
  // blocked, threaded dgetrf runs (not an unblocked path).
  const int n = 700;
  const Eigen::MatrixXd a = test_matrix(n);
  const Eigen::VectorXd b = Eigen::VectorXd::LinSpaced(n, 1.0, -0.5);
  DenseSolver e, l;
  ASSERT_TRUE(e.factorize(a, true, LuBackend::eigen).ok);
  const SolveStatus sl = l.factorize(a, true, LuBackend::lapack);
  ASSERT_TRUE(sl.ok);
  Eigen::VectorXd xe, xl;
  ASSERT_TRUE(e.solve(b, xe).ok);
  ASSERT_TRUE(l.solve(b, xl).ok);
  // Both are backward stable: each solution's error is <= cond_1 * c n eps
  // with c of order 1 for GEPP with small growth (Higham, thm 9.5); their
  // difference is bounded by twice that. cond_1 = 1/rcond (~2e5 here).
  const double bound = 2.0 * n * std::numeric_limits<double>::epsilon() / sl.rcond;
  const double diff = (xe - xl).lpNorm<Eigen::Infinity>() / xe.lpNorm<Eigen::Infinity>();
  EXPECT_LE(diff, bound);
  // And they are not the same computation: a difference of exactly zero
  // would mean the LAPACK path silently ran Eigen's LU.
  EXPECT_GT(diff, 0.0);
  EXPECT_NE(lapack_provider(), "none");
}
