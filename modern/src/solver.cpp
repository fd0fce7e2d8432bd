// solver.cpp
#include "vlmfig/solver.hpp"

#include <cmath>
#include <limits>
#include <sstream>

namespace vlmfig {

SolveStatus DenseSolver::factorize(const Eigen::MatrixXd& a, bool equilibrate) {
  ok_ = false;
  SolveStatus st;
  if (a.rows() != a.cols() || a.rows() == 0) {
    st.message = "influence matrix is not square and non-empty";
    return st;
  }
  if (!a.allFinite()) {
    st.message = "influence matrix has non-finite entries";
    return st;
  }
  row_scale_.resize(0);
  if (equilibrate) {
    row_scale_ = a.cwiseAbs().rowwise().maxCoeff();
    for (Eigen::Index i = 0; i < row_scale_.size(); ++i) {
      if (!(row_scale_(i) > 0.0)) {
        st.message = "influence matrix is singular (zero row " + std::to_string(i) + ")";
        return st;
      }
      row_scale_(i) = 1.0 / row_scale_(i);
    }
    lu_.compute(row_scale_.asDiagonal() * a);
  } else {
    lu_.compute(a);
  }
  const auto& m = lu_.matrixLU();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    if (m(i, i) == 0.0) {
      st.message = "influence matrix is singular (zero pivot at row " + std::to_string(i) + ")";
      return st;
    }
  }
  st.rcond = rcond_ = lu_.rcond();
  if (!(st.rcond >= kMinRcond)) {
    std::ostringstream os;
    os << "influence matrix is ill-conditioned (rcond = " << st.rcond << " < " << kMinRcond << ")";
    st.message = os.str();
    return st;
  }
  ok_ = true;
  st.ok = true;
  return st;
}

SolveStatus DenseSolver::solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& x) const {
  SolveStatus st;
  if (!ok_) {
    st.message = "solve called without a valid factorisation";
    return st;
  }
  if (rhs.size() != lu_.rows() || !rhs.allFinite()) {
    st.message = "right-hand side has the wrong size or non-finite entries";
    return st;
  }
  x = row_scale_.size() ? Eigen::VectorXd(lu_.solve(row_scale_.cwiseProduct(rhs))) : Eigen::VectorXd(lu_.solve(rhs));
  if (!x.allFinite()) {
    st.message = "solution is not finite";
    return st;
  }
  st.ok = true;
  st.rcond = rcond_;  // estimated once, by factorize
  return st;
}

SolveStatus DenseSolver::refine(const Eigen::MatrixXd& a, const Eigen::VectorXd& rhs, Eigen::VectorXd& x,
                                int& steps, int max_steps) const {
  SolveStatus st;
  steps = 0;
  if (!ok_ || a.rows() != lu_.rows() || a.cols() != lu_.cols() || rhs.size() != a.rows()) {
    st.message = "refine called without a matching factorisation";
    return st;
  }
  auto lu_solve = [&](const Eigen::VectorXd& b) -> Eigen::VectorXd {
    return row_scale_.size() ? Eigen::VectorXd(lu_.solve(row_scale_.cwiseProduct(b))) : Eigen::VectorXd(lu_.solve(b));
  };
  if (x.size() != rhs.size() || !x.allFinite()) x = lu_solve(rhs);
  const double anorm = a.cwiseAbs().rowwise().sum().maxCoeff();
  const double bnorm = rhs.lpNorm<Eigen::Infinity>();
  double previous = std::numeric_limits<double>::infinity();
  for (;;) {
    const Eigen::VectorXd r = rhs - a * x;
    const double eta = r.lpNorm<Eigen::Infinity>() / (anorm * x.lpNorm<Eigen::Infinity>() + bnorm);
    if (!std::isfinite(eta)) {
      st.message = "refinement diverged";
      return st;
    }
    if (eta <= kRefineTolerance) break;
    if (steps >= max_steps || !(eta < 0.5 * previous)) {
      st.message = "refinement stalled";
      return st;
    }
    previous = eta;
    x += lu_solve(r);
    ++steps;
  }
  st.ok = true;  // rcond: not estimated here (it is the factorised matrix's)
  return st;
}

}  // namespace vlmfig
