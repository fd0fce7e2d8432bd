# Golden regression references (label golden): the legacy variant's JSON
# result of every case in cases/ must equal expected/<case>.json, the
# reference variant's expected_reference/<case>.json, within rtol 1e-10,
# atol 1e-12. The `vlmfig diff` contract (DiffCli, DiffLibrary) in the same
# binary is labelled unit: golden is regression only, not validation.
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
gtest_discover_tests(golden_test TEST_FILTER "CaseMatrix/*" PROPERTIES LABELS golden DISCOVERY_TIMEOUT 60)
gtest_discover_tests(golden_test TEST_FILTER "Diff*" PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
