# Robustness (issue 7): bad input is refused with a message naming the key or
# the place; fuzzer findings are replayed as regression cases.
add_executable(robustness_test reader_robustness_test.cpp)
target_link_libraries(robustness_test PRIVATE vlmfig::vlmfig GTest::gtest_main)
target_compile_options(robustness_test PRIVATE -Wall -Wextra -Wpedantic
  $<$<BOOL:${VLMFIG_WERROR}>:-Werror>)
target_compile_definitions(robustness_test PRIVATE
  VLMFIG_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/fuzz/regressions")
gtest_discover_tests(robustness_test PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
