// solver.cpp
#include "vlmfig/solver.hpp"

#include <cmath>
#include <sstream>

namespace vlmfig {

SolveStatus DenseSolver::factorize(const Eigen::MatrixXd& a) {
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
  lu_.compute(a);
  const auto& m = lu_.matrixLU();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    if (m(i, i) == 0.0) {
      st.message = "influence matrix is singular (zero pivot at row " + std::to_string(i) + ")";
      return st;
    }
  }
  st.rcond = lu_.rcond();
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
  x = lu_.solve(rhs);
  if (!x.allFinite()) {
    st.message = "solution is not finite";
    return st;
  }
  st.ok = true;
  st.rcond = lu_.rcond();
  return st;
}

}  // namespace vlmfig
