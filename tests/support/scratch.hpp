// scratch.hpp - where tests put their files: under the build tree, never /tmp.
//
// VLMFIG_TEST_SCRATCH (a compile definition of every test target, set in
// tests/CMakeLists.txt) is BUILD/tests/scratch. scratch_dir(tag) makes a new
// directory there, unique to the process and call, and removes it when the
// test process exits (ctest runs each test in its own process), so a run
// leaves nothing behind; a crashed test leaves its directory under the build
// tree, where `rm -rf build/tests/scratch` or a fresh build clears it.
#pragma once

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#ifndef VLMFIG_TEST_SCRATCH
#error "VLMFIG_TEST_SCRATCH must be defined (tests/CMakeLists.txt)"
#endif

namespace vlmfig_test {

namespace detail {
struct ScratchRegistry {
  std::mutex m;
  std::vector<std::filesystem::path> dirs;
  ~ScratchRegistry() {
    std::error_code ec;
    for (const auto& d : dirs) std::filesystem::remove_all(d, ec);
  }
};
inline ScratchRegistry& scratch_registry() {
  static ScratchRegistry r;
  return r;
}
}  // namespace detail

// A fresh directory BUILD/tests/scratch/TAG_PID_N, removed at process exit.
inline std::filesystem::path scratch_dir(const std::string& tag) {
  static std::atomic<int> counter{0};
  auto& reg = detail::scratch_registry();  // constructed before any use: destroyed after it
  const auto dir = std::filesystem::path(VLMFIG_TEST_SCRATCH) /
                   (tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);  // a stale one of a crashed run with the same pid
  std::filesystem::create_directories(dir);
  std::lock_guard<std::mutex> lock(reg.m);
  reg.dirs.push_back(dir);
  return dir;
}

// One directory per process for a test's loose files (same lifetime).
inline const std::filesystem::path& process_scratch() {
  static const std::filesystem::path d = scratch_dir("files");
  return d;
}

}  // namespace vlmfig_test
