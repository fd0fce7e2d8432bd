// parallel.hpp - the library's worker-thread count.
//
// Results never depend on it: every parallel loop writes disjoint outputs
// and every reduction runs in a fixed order (tests/unit/threads_test.cpp).
#pragma once

namespace vlmfig {

// n >= 1: use n threads; n = 0: all cores (the default). Also
// pin_library_threads().
void set_thread_count(int n);
// The libraries' own threads are fixed at one: OpenBLAS (whatever
// OPENBLAS_NUM_THREADS says) and Eigen's parallel products. OpenBLAS's
// threaded dgetrf gives different round-off for different thread counts
// (measured at 400 panels: CL, CM and Kp differ by up to 3e-8 between
// OPENBLAS_NUM_THREADS=1 and 2, and repeated 2-thread runs differ among
// themselves), and Eigen's product blocking depends on its thread count;
// the library's parallelism is in its own loops. Idempotent; called by
// set_thread_count and before every dense factorisation (solver.hpp).
void pin_library_threads() noexcept;
// The count parallel loops use now (1 without OpenMP).
int thread_count() noexcept;

}  // namespace vlmfig
