// parallel.hpp - the library's worker-thread count.
//
// Results never depend on it: every parallel loop writes disjoint outputs
// and every reduction runs in a fixed order (tests/unit/threads_test.cpp).
#pragma once

namespace vlmfig {

// n >= 1: use n threads; n = 0: all cores (the default).
// The LAPACK provider of the reference LU (solver.hpp) keeps its own thread
// count (OpenBLAS: OPENBLAS_NUM_THREADS, default all cores): OpenBLAS's
// dgetrf gives different round-off for different thread counts (measured:
// 1 vs 2 threads differ by 1e-11 in the factors at n = 1600), so tying it
// to this setting would make results depend on it.
void set_thread_count(int n);
// The count parallel loops use now (1 without OpenMP).
int thread_count() noexcept;

}  // namespace vlmfig
