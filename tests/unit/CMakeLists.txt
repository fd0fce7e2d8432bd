# Unit tests of the modern library and CLI (label: unit).
add_executable(vlmfig_unit_tests
  kernels_test.cpp
  images_test.cpp
  planform_test.cpp
  lattice_test.cpp
  solver_test.cpp
  toml_reader_test.cpp
  writers_test.cpp
  analysis_test.cpp
  cli_test.cpp
  surface_test.cpp
  reference_physics_test.cpp
  reference_variants_test.cpp
)
target_link_libraries(vlmfig_unit_tests PRIVATE vlmfig::vlmfig GTest::gtest_main)
set(_w -Wall -Wextra -Wpedantic)
if(VLMFIG_WERROR)
  list(APPEND _w -Werror)
endif()
target_compile_options(vlmfig_unit_tests PRIVATE ${_w})
target_compile_definitions(vlmfig_unit_tests PRIVATE
  VLMFIG_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples"
  VLMFIG_CLI="$<TARGET_FILE:vlmfig_cli>"
  VLMFIG_BIN_DIR="$<TARGET_FILE_DIR:vlmfig_cli>")
add_dependencies(vlmfig_unit_tests vlmfig_cli)
gtest_discover_tests(vlmfig_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
