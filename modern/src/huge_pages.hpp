// huge_pages.hpp - internal: large dense matrices on transparent huge pages.
//
// The influence matrix and its LU factors of a large lattice are tens to
// hundreds of MiB, written once per solve. On 4 KiB pages their first touch
// costs one page fault per 4 KiB (18,000 faults for a 40 x 40 lattice; in a
// virtual machine each costs microseconds: docs/performance.md measures
// it). Asking for transparent huge pages (madvise MADV_HUGEPAGE, honoured
// when /sys/kernel/mm/transparent_hugepage/enabled is "madvise" or
// "always") makes that one fault per 2 MiB. A hint only: values are never
// affected, and where THP is unavailable nothing changes.
#pragma once

#include <Eigen/Dense>
#include <cstddef>
#include <cstdint>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace vlmfig::detail {

// Resize m to rows x cols (contents undefined, as Eigen's resize) and, for
// a fresh allocation of at least 8 MiB, advise huge pages before the first
// touch. No-op (keeps the memory) when the size is already right.
inline void resize_on_huge_pages(Eigen::MatrixXd& m, Eigen::Index rows, Eigen::Index cols) {
  if (m.rows() == rows && m.cols() == cols) return;
  m.resize(rows, cols);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const std::size_t bytes = sizeof(double) * static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  if (bytes < 4 * kHuge) return;
  const auto begin = reinterpret_cast<std::uintptr_t>(m.data());
  const std::uintptr_t lo = (begin + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t hi = (begin + bytes) & ~(kHuge - 1);
  if (hi > lo) (void)madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);  // a hint: failure is harmless
#endif
}

}  // namespace vlmfig::detail
