// parallel.hpp - the library's worker-thread count.
//
// Results never depend on it: every parallel loop writes disjoint outputs
// and every reduction runs in a fixed order (tests/unit/threads_test.cpp).
#pragma once

namespace vlmfig {

// n >= 1: use n threads; n = 0: all cores (the default).
void set_thread_count(int n);
// The count parallel loops use now (1 without OpenMP).
int thread_count() noexcept;

}  // namespace vlmfig
