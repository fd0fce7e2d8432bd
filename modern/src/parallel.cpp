// parallel.cpp - thread count (OpenMP when built with it).
#include "vlmfig/parallel.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace vlmfig {

void set_thread_count(int n) {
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
