# Library layers (label: layers, unit): the solver library stands alone and
# no layer uses one above it (modern/CMakeLists.txt, docs/cpp-api.md).
#
# layers.solver_alone links the solver library alone, with every member of
# its archive forced in (WHOLE_ARCHIVE): a solver source that calls into the
# io, plot or report libraries leaves an undefined symbol and this target
# fails to link (the build fails). The test then reads, solves and writes a
# case with the solver only.
set(_w -Wall -Wextra -Wpedantic)
if(VLMFIG_WERROR)
  list(APPEND _w -Werror)
endif()
add_executable(solver_alone_test solver_alone_test.cpp)
get_target_property(_solver_type vlmfig TYPE)
if(_solver_type STREQUAL "STATIC_LIBRARY")
  target_link_libraries(solver_alone_test PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,vlmfig>")
else()
  # A shared library is linked whole; an undefined symbol fails the link.
  target_link_libraries(solver_alone_test PRIVATE vlmfig)
endif()
target_link_libraries(solver_alone_test PRIVATE GTest::gtest_main)
target_compile_options(solver_alone_test PRIVATE ${_w})
target_compile_definitions(solver_alone_test PRIVATE VLMFIG_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
# One ctest for the program (gtest_discover_tests would drop the second label).
add_test(NAME layers.solver_alone COMMAND solver_alone_test)
set_tests_properties(layers.solver_alone PROPERTIES LABELS "layers;unit")

# layers.dependencies: every source and public header includes only headers
# of its own layer and of the layers its library links; the solver links no
# tool library; the layer links are acyclic.
add_test(NAME layers.dependencies
  COMMAND ${CMAKE_COMMAND} -DLAYERS_FILE=${VLMFIG_LAYERS_FILE}
          -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/modern/include
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(layers.dependencies PROPERTIES LABELS "layers;unit")
# The checker must catch what it is for: a solver source including a report
# header, and the solver linking a tool library (fixtures written by the
# script itself under the build tree).
add_test(NAME layers.dependencies_self_test
  COMMAND ${CMAKE_COMMAND} -DLAYERS_FILE=${VLMFIG_LAYERS_FILE}
          -DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/modern/include
          -DSELF_TEST_DIR=${CMAKE_CURRENT_BINARY_DIR}/self_test
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(layers.dependencies_self_test PROPERTIES LABELS "layers;unit")
