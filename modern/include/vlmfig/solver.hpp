// solver.hpp - dense factorisation behind one interface; status + message.
//
// Replaces IMSL LEQT1F (Gaussian elimination with partial pivoting) by
// Eigen's PartialPivLU. A singular or ill-conditioned matrix, or a non-finite
// solution, is reported as an error, never returned as NaN.
#pragma once

#include <Eigen/Dense>
#include <string>

namespace vlmfig {

struct SolveStatus {
  bool ok = false;
  std::string message;
  double rcond = 0.0;  // reciprocal condition estimate (1-norm)
};

class DenseSolver {
 public:
  // Matrices with rcond below this are rejected as numerically singular.
  static constexpr double kMinRcond = 1e-14;

  SolveStatus factorize(const Eigen::MatrixXd& a);
  // Solve with the current factorisation; several right-hand sides may be
  // solved against one factorisation.
  SolveStatus solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& x) const;
  bool factorized() const noexcept { return ok_; }

 private:
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  bool ok_ = false;
};

}  // namespace vlmfig
