// solver.cpp
#include "vlmfig/solver.hpp"

#include "huge_pages.hpp"
#include "vlmfig/parallel.hpp"

#include <atomic>
#include <cmath>
#include <limits>
#include <sstream>

#ifdef VLMFIG_HAVE_LAPACK
// LAPACK's Fortran interface (gfortran conventions: arguments by reference,
// a hidden length after the arguments for each CHARACTER argument).
extern "C" {
void dgetrf_(const int* m, const int* n, double* a, const int* lda, int* ipiv, int* info);
void dgetrs_(const char* trans, const int* n, const int* nrhs, const double* a, const int* lda, const int* ipiv,
             double* b, const int* ldb, int* info, std::size_t trans_len);
// OpenBLAS only; weak, so that another provider links too (null then).
char* openblas_get_config() __attribute__((weak));
char* openblas_get_corename() __attribute__((weak));
}
#endif

namespace vlmfig {

namespace {
std::atomic<bool> g_lapack_lu{true};

#ifdef VLMFIG_HAVE_LAPACK
// dgecon's 1-norm estimate (LAPACK 3.11 dgecon + dlacn2: Hager's method
// with Higham's refinements, at most 5 iterations, and the alternating-sign
// test vector) of rcond = 1 / (|A|_1 |A^-1|_1) from dgetrf's factors L U,
// step for step, with the triangular solves done by Eigen. OpenBLAS's own
// dgecon rounds differently with the thread count OpenBLAS was started
// with (OPENBLAS_NUM_THREADS, even after openblas_set_num_threads(1)):
// measured at 400 panels, rcond differed in its last digits between 1 and
// 2; Eigen's triangular solves of one vector use no threads. The row
// permutation does not change the 1-norm of the inverse (dgecon ignores it).
double lu_rcond_1norm(const Eigen::MatrixXd& lu, double anorm) {
  const Eigen::Index n = lu.rows();
  if (n == 0 || !(anorm > 0.0)) return 0.0;
  auto solve = [&lu](Eigen::VectorXd& x, bool transposed) {  // x := (LU)^-1 x or (LU)^-T x
    if (!transposed) {
      lu.triangularView<Eigen::UnitLower>().solveInPlace(x);
      lu.triangularView<Eigen::Upper>().solveInPlace(x);
    } else {
      lu.transpose().triangularView<Eigen::Lower>().solveInPlace(x);
      lu.transpose().triangularView<Eigen::UnitUpper>().solveInPlace(x);
    }
  };
  auto sign = [](double v) { return v >= 0.0 ? 1.0 : -1.0; };
  auto idamax = [](const Eigen::VectorXd& x) {  // first index of the largest |x_i|
    Eigen::Index j = 0;
    for (Eigen::Index i = 1; i < x.size(); ++i)
      if (std::fabs(x(i)) > std::fabs(x(j))) j = i;
    return j;
  };
  Eigen::VectorXd x = Eigen::VectorXd::Constant(n, 1.0 / static_cast<double>(n));
  solve(x, false);
  double est = x.cwiseAbs().sum();
  if (n > 1) {
    Eigen::VectorXd xs = x.unaryExpr(sign);
    x = xs;
    solve(x, true);
    Eigen::Index j = idamax(x);
    for (int iter = 2;; ++iter) {
      x.setZero();
      x(j) = 1.0;
      solve(x, false);
      const double estold = est;
      est = x.cwiseAbs().sum();
      bool repeated = true;
      for (Eigen::Index i = 0; i < n && repeated; ++i) repeated = sign(x(i)) == xs(i);
      if (repeated || est <= estold) break;  // converged, or cycling
      xs = x.unaryExpr(sign);
      x = xs;
      solve(x, true);
      const Eigen::Index jlast = j;
      j = idamax(x);
      if (!(x(jlast) != std::fabs(x(j)) && iter < 5)) break;
    }
    // Higham's alternating-sign vector guards against an underestimate.
    for (Eigen::Index i = 0; i < n; ++i)
      x(i) = (i % 2 == 0 ? 1.0 : -1.0) * (1.0 + static_cast<double>(i) / static_cast<double>(n - 1));
    solve(x, false);
    est = std::max(est, 2.0 * (x.cwiseAbs().sum() / static_cast<double>(3 * n)));
  }
  return est > 0.0 ? (1.0 / est) / anorm : 0.0;
}
#endif
}  // namespace

bool lapack_lu_available() noexcept {
#ifdef VLMFIG_HAVE_LAPACK
  return true;
#else
  return false;
#endif
}

LuBackend reference_lu_backend() noexcept {
  return lapack_lu_available() && g_lapack_lu.load() ? LuBackend::lapack : LuBackend::eigen;
}

void set_lapack_lu(bool on) noexcept { g_lapack_lu.store(on); }

std::string lapack_provider() {
#ifdef VLMFIG_HAVE_LAPACK
  if (openblas_get_config != nullptr) {
    std::string s = openblas_get_config();
    if (openblas_get_corename != nullptr) s += std::string(", core ") + openblas_get_corename();
    return s;
  }
  return VLMFIG_LAPACK_NAME;
#else
  return "none";
#endif
}

SolveStatus DenseSolver::factorize(const Eigen::MatrixXd& a, bool equilibrate, LuBackend backend) {
  pin_library_threads();  // the factors must not depend on a thread count (parallel.hpp)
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
  if (backend == LuBackend::lapack && !lapack_lu_available()) {
    st.message = "LAPACK LU requested but the library was built without LAPACK (VLMFIG_LAPACK_LU)";
    return st;
  }
  if (backend == LuBackend::lapack && a.rows() > std::numeric_limits<int>::max() / a.rows()) {
    st.message = "influence matrix too large for LAPACK's 32-bit indices";
    return st;
  }
  backend_ = backend;
  n_ = a.rows();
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
  }
  if (backend == LuBackend::eigen) {
    lapack_lu_.resize(0, 0);
    ipiv_.clear();
    if (equilibrate) {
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
  } else {
#ifdef VLMFIG_HAVE_LAPACK
    lu_ = Eigen::PartialPivLU<Eigen::MatrixXd>();  // release the other back-end's factors
    detail::resize_on_huge_pages(lapack_lu_, n_, n_);
    if (equilibrate) {
      lapack_lu_.noalias() = row_scale_.asDiagonal() * a;
    } else {
      lapack_lu_ = a;
    }
    const int n = static_cast<int>(n_);
    // 1-norm of the matrix factorised, for the condition estimate.
    const double anorm = lapack_lu_.cwiseAbs().colwise().sum().maxCoeff();
    ipiv_.assign(static_cast<std::size_t>(n), 0);
    int info = 0;
    dgetrf_(&n, &n, lapack_lu_.data(), &n, ipiv_.data(), &info);
    if (info > 0) {
      st.message = "influence matrix is singular (zero pivot at row " + std::to_string(info - 1) + ")";
      return st;
    }
    if (info < 0) {
      st.message = "LAPACK dgetrf rejected argument " + std::to_string(-info);
      return st;
    }
    st.rcond = rcond_ = lu_rcond_1norm(lapack_lu_, anorm);
#endif
  }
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

Eigen::VectorXd DenseSolver::lu_solve(const Eigen::VectorXd& b) const {
  if (backend_ == LuBackend::eigen)
    return row_scale_.size() ? Eigen::VectorXd(lu_.solve(row_scale_.cwiseProduct(b))) : Eigen::VectorXd(lu_.solve(b));
  Eigen::VectorXd x = row_scale_.size() ? Eigen::VectorXd(row_scale_.cwiseProduct(b)) : b;
#ifdef VLMFIG_HAVE_LAPACK
  const int n = static_cast<int>(n_), one = 1;
  int info = 0;
  dgetrs_("N", &n, &one, lapack_lu_.data(), &n, ipiv_.data(), x.data(), &n, &info, 1);
  if (info != 0) x.setConstant(std::numeric_limits<double>::quiet_NaN());  // callers reject non-finite x
#endif
  return x;
}

SolveStatus DenseSolver::solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& x) const {
  SolveStatus st;
  if (!ok_) {
    st.message = "solve called without a valid factorisation";
    return st;
  }
  if (rhs.size() != n_ || !rhs.allFinite()) {
    st.message = "right-hand side has the wrong size or non-finite entries";
    return st;
  }
  x = lu_solve(rhs);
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
  if (!ok_ || a.rows() != n_ || a.cols() != n_ || rhs.size() != a.rows()) {
    st.message = "refine called without a matching factorisation";
    return st;
  }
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
