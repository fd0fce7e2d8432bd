# Cross-check (issues 3 and 5): the modern solver's legacy variant against
# the Fortran port on a matrix of cases, every coefficient to 1e-9 relative.
add_executable(crosscheck_test crosscheck_test.cpp)
target_link_libraries(crosscheck_test PRIVATE vlmfig::tools GTest::gtest_main)
target_compile_options(crosscheck_test PRIVATE -Wall -Wextra -Wpedantic
  $<$<BOOL:${VLMFIG_WERROR}>:-Werror>)
target_compile_definitions(crosscheck_test PRIVATE
  VLMFIG_LEGACY="$<TARGET_FILE:vlmfig-legacy>"
  VLMFIG_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  VLMFIG_CROSSCHECK_CSV="${CMAKE_BINARY_DIR}/crosscheck.csv")
add_dependencies(crosscheck_test vlmfig-legacy)
gtest_discover_tests(crosscheck_test PROPERTIES LABELS crosscheck DISCOVERY_TIMEOUT 60)
