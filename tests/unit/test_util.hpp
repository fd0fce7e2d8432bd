// Shared helpers for the unit tests.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace vlmfig::test {

// Relative comparison with an absolute floor near zero.
inline ::testing::AssertionResult near_rel(double actual, double expected, double rel, double abs_floor = 1e-300) {
  const double tol = std::max(rel * std::fabs(expected), abs_floor);
  if (std::fabs(actual - expected) <= tol) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "actual " << actual << " expected " << expected << " (|diff| "
                                       << std::fabs(actual - expected) << " > tol " << tol << ")";
}

}  // namespace vlmfig::test
