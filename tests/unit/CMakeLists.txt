# Unit tests of the modern library and CLI (label: unit).
# Every *_test.cpp here is part of the unit suite (a new file needs no edit).
file(GLOB _unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(vlmfig_unit_tests ${_unit_sources})
target_link_libraries(vlmfig_unit_tests PRIVATE vlmfig::tools GTest::gtest_main)
set(_w -Wall -Wextra -Wpedantic)
if(VLMFIG_WERROR)
  list(APPEND _w -Werror)
endif()
target_compile_options(vlmfig_unit_tests PRIVATE ${_w})
# bench/scaling_case.hpp: the scaling-table case the treecode and performance-path tests check.
target_include_directories(vlmfig_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench)
target_compile_definitions(vlmfig_unit_tests PRIVATE
  VLMFIG_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  VLMFIG_CLI="$<TARGET_FILE:vlmfig_cli>"
  VLMFIG_BIN_DIR="$<TARGET_FILE_DIR:vlmfig_cli>")
add_dependencies(vlmfig_unit_tests vlmfig_cli)
gtest_discover_tests(vlmfig_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
