# Golden regression references (label golden): the legacy variant's JSON
# result of every case in cases/ must equal expected/<case>.json within
# rtol 1e-10, atol 1e-12. Also the `vlmfig diff` CLI contract.
# Registered by tests/CMakeLists.txt.
set(_w -Wall -Wextra -Wpedantic)
if(VLMFIG_WERROR)
  list(APPEND _w -Werror)
endif()
add_executable(golden_test golden_test.cpp)
target_link_libraries(golden_test PRIVATE vlmfig::tools GTest::gtest_main)
target_compile_options(golden_test PRIVATE ${_w})
target_compile_definitions(golden_test PRIVATE
  VLMFIG_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  VLMFIG_CLI="$<TARGET_FILE:vlmfig_cli>")
add_dependencies(golden_test vlmfig_cli)
# The golden tests are also validation tests; a list in gtest_discover_tests
# PROPERTIES keeps only its first item, so the second label is the directory's.
set_property(DIRECTORY PROPERTY LABELS validation)
gtest_discover_tests(golden_test PROPERTIES LABELS golden DISCOVERY_TIMEOUT 60)
