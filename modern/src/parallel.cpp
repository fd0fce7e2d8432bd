// parallel.cpp - thread count (OpenMP when built with it).
#include "vlmfig/parallel.hpp"

#include <Eigen/Core>
#include <mutex>

#ifdef _OPENMP
#include <omp.h>
#endif

// OpenBLAS only; weak, so that another BLAS links too (null then).
extern "C" void openblas_set_num_threads(int n) __attribute__((weak));

namespace vlmfig {

void pin_library_threads() noexcept {
  static std::once_flag once;
  std::call_once(once, [] {
    if (openblas_set_num_threads != nullptr) openblas_set_num_threads(1);
    Eigen::setNbThreads(1);
  });
}

void set_thread_count(int n) {
  pin_library_threads();
#ifdef _OPENMP
  omp_set_num_threads(n >= 1 ? n : omp_get_num_procs());
#else
  (void)n;
#endif
}

int thread_count() noexcept {
#ifdef _OPENMP
  return omp_get_max_threads();
#else
  return 1;
#endif
}

}  // namespace vlmfig
