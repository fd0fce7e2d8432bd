# GoogleTest harness. Each sub-folder registers its own tests with labels
# (unit, crosscheck, validation, legacy).
find_package(GTest REQUIRED)
include(GoogleTest)
# Tests write their files under BUILD/tests/scratch, never /tmp, and remove
# them when done (support/scratch.hpp).
add_compile_definitions(VLMFIG_TEST_SCRATCH="${CMAKE_CURRENT_BINARY_DIR}/scratch")
# Every sub-folder with a CMakeLists.txt (support/ has none) is added, in
# name order: a new suite needs no edit here.
file(GLOB _suites LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _suites)
foreach(sub IN LISTS _suites)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()

# Every generated file at once (scripts/regenerate.sh lists them and the one
# command behind each): `cmake --build build --target regenerate` rewrites
# them, `--target regenerate-check` lists what would change (writes nothing).
find_program(VLMFIG_REGEN_BASH bash)
if(VLMFIG_REGEN_BASH)
  foreach(_mode regenerate regenerate-check)
    set(_flag "")
    if(_mode STREQUAL "regenerate-check")
      set(_flag "--check")
    endif()
    add_custom_target(${_mode}
      COMMAND ${VLMFIG_REGEN_BASH} ${PROJECT_SOURCE_DIR}/scripts/regenerate.sh ${_flag} ${PROJECT_BINARY_DIR}
      DEPENDS vlmfig_cli vlmfig-legacy bad_input_test
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
      USES_TERMINAL
      VERBATIM)
  endforeach()
endif()
