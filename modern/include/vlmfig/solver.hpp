// solver.hpp - dense factorisation behind one interface; status + message.
//
// Replaces IMSL LEQT1F (Gaussian elimination with partial pivoting) by one
// of two LU back-ends, both Gaussian elimination with partial (row) pivoting:
//   LuBackend::eigen   Eigen's PartialPivLU: portable, always built; the
//                      legacy variant's (its numerics are the 1990 code's).
//   LuBackend::lapack  LAPACK dgetrf / dgetrs (rcond: dgecon's estimator,
//                      run on their factors in solver.cpp) of the library the
//                      build found (OpenBLAS when installed, else the
//                      system's liblapack; docs/performance.md): the
//                      reference variant's default when built
//                      (lapack_lu_available()).
// The two agree to round-off: same pivoting rule, different blocking and
// summation order, so the solutions differ by a few units of
// cond(A) * n * eps (tests/unit/solver_test.cpp states the bound).
// A singular or ill-conditioned matrix, or a non-finite solution, is
// reported as an error, never returned as NaN.
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace vlmfig {

enum class LuBackend { eigen, lapack };

// True when the library was built with a LAPACK provider (CMake option
// VLMFIG_LAPACK_LU and a LAPACK found).
bool lapack_lu_available() noexcept;
// The back-end the reference variant uses (lapack when available, unless
// set_lapack_lu(false): tests and benchmarks compare the two).
LuBackend reference_lu_backend() noexcept;
void set_lapack_lu(bool on) noexcept;
// Which LAPACK ran: OpenBLAS's configuration string and core type when the
// provider is OpenBLAS, else the library's file name; "none" without one.
std::string lapack_provider();

struct SolveStatus {
  bool ok = false;
  std::string message;
  double rcond = 0.0;  // reciprocal condition estimate (1-norm)
};

class DenseSolver {
 public:
  // Matrices with rcond below this are rejected as numerically singular.
  static constexpr double kMinRcond = 1e-14;

  // equilibrate: factorise D a with D = diag(1 / max_j |a_ij|) (rows scaled
  // to unit max norm, LAPACK's DGEEQU row part); solves and refinement apply
  // D to the right-hand side. The solution is the same up to round-off, and
  // rcond is that of D a: independent of the panel sizes that scale a
  // row (a control point's distance to its own vortex). The legacy variant
  // factorises a itself, as the listing's LEQT1F.
  SolveStatus factorize(const Eigen::MatrixXd& a, bool equilibrate = false, LuBackend backend = LuBackend::eigen);
  // Solve with the current factorisation; several right-hand sides may be
  // solved against one factorisation.
  SolveStatus solve(const Eigen::VectorXd& rhs, Eigen::VectorXd& x) const;
  bool factorized() const noexcept { return ok_; }
  LuBackend backend() const noexcept { return backend_; }
  // Solve a x = rhs for a matrix `a` close to the factorised one (a later
  // wake iteration) by iterative refinement preconditioned with the current
  // factorisation: x <- x + LU^-1 (rhs - a x), starting from the x given
  // (e.g. the previous circulation). Succeeds when the normwise backward
  // error |rhs - a x|_inf / (|a|_inf |x|_inf + |rhs|_inf) is below
  // kRefineTolerance (a direct LU solve reaches ~1e-16); fails, without
  // touching the factorisation, when it stops contracting (halving per
  // step) or after max_steps: the caller re-factors `a`. steps = number of
  // preconditioned corrections applied.
  static constexpr double kRefineTolerance = 1e-14;
  SolveStatus refine(const Eigen::MatrixXd& a, const Eigen::VectorXd& rhs, Eigen::VectorXd& x, int& steps,
                     int max_steps = 30) const;

 private:
  Eigen::VectorXd lu_solve(const Eigen::VectorXd& b) const;  // D applied, no checks
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;  // LuBackend::eigen
  Eigen::MatrixXd lapack_lu_;                // LuBackend::lapack: dgetrf's factors
  std::vector<int> ipiv_;                    //   and its pivots (1-based)
  LuBackend backend_ = LuBackend::eigen;
  Eigen::Index n_ = 0;
  Eigen::VectorXd row_scale_;  // D (empty: not equilibrated)
  double rcond_ = 0.0;
  bool ok_ = false;
};

}  // namespace vlmfig
