// shared_runner.hpp - one report::Runner for the whole validation_test
// process: the report staleness test, the paper-claims test and the accuracy
// tests all run the same engine set-ups (the report is their union), and the
// Runner caches every run by its Spec, so in one process each is computed
// once. tests/validation/CMakeLists.txt runs those tests as one ctest test
// (Validation.ReportClaimsAccuracy) for that reason (issue 24).
#pragma once

#include "vlmfig/report/sim.hpp"

namespace vlmfig_test {

inline vlmfig::report::Runner& shared_runner() {
  static vlmfig::report::Runner runner(VLMFIG_LEGACY);
  return runner;
}

}  // namespace vlmfig_test
