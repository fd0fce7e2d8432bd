# Robustness (issue 7): bad input is refused with a message naming the key or
# the place; fuzzer findings are replayed as regression cases.
add_executable(robustness_test reader_robustness_test.cpp validate_limits_test.cpp)
target_link_libraries(robustness_test PRIVATE vlmfig::tools GTest::gtest_main)
target_compile_options(robustness_test PRIVATE -Wall -Wextra -Wpedantic
  $<$<BOOL:${VLMFIG_WERROR}>:-Werror>)
target_compile_definitions(robustness_test PRIVATE
  VLMFIG_FUZZ_REGRESSIONS="${PROJECT_SOURCE_DIR}/fuzz/regressions")
gtest_discover_tests(robustness_test PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# The bad-input matrix through the real CLI; renders reports/robustness.md
# (VLMFIG_UPDATE_REPORTS=1 ctest -R BadInput rewrites it).
add_executable(bad_input_test bad_input_test.cpp)
target_link_libraries(bad_input_test PRIVATE vlmfig::tools GTest::gtest_main)
target_compile_options(bad_input_test PRIVATE -Wall -Wextra -Wpedantic
  $<$<BOOL:${VLMFIG_WERROR}>:-Werror>)
target_compile_definitions(bad_input_test PRIVATE
  VLMFIG_CLI="$<TARGET_FILE:vlmfig_cli>"
  VLMFIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(bad_input_test vlmfig_cli)
if(TARGET vlmfig-legacy)  # the Fortran port's namelist checks (second table)
  target_compile_definitions(bad_input_test PRIVATE VLMFIG_LEGACY="$<TARGET_FILE:vlmfig-legacy>")
  add_dependencies(bad_input_test vlmfig-legacy)
endif()
gtest_discover_tests(bad_input_test PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
