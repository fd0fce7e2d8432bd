# The numerical lifting line against closed forms and the vortex lattice
# (label lifting_line).
add_executable(lifting_line_tests lifting_line_test.cpp)
target_link_libraries(lifting_line_tests PRIVATE vlmfig::vlmfig GTest::gtest_main)
# The example case files (a delta wing for the range warning).
target_compile_definitions(lifting_line_tests PRIVATE VLMFIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set(_w -Wall -Wextra -Wpedantic)
if(VLMFIG_WERROR)
  list(APPEND _w -Werror)
endif()
target_compile_options(lifting_line_tests PRIVATE ${_w})
# Also unit (the directory's label): -L unit runs every test of the modern library.
set_property(DIRECTORY PROPERTY LABELS unit)
gtest_discover_tests(lifting_line_tests PROPERTIES LABELS lifting_line DISCOVERY_TIMEOUT 60)
