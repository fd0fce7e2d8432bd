# GoogleTest harness. Each sub-folder registers its own tests with labels
# (unit, crosscheck, validation, legacy).
find_package(GTest REQUIRED)
include(GoogleTest)
# Every sub-folder with a CMakeLists.txt (support/ has none) is added, in
# name order: a new suite needs no edit here.
file(GLOB _suites LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
list(SORT _suites)
foreach(sub IN LISTS _suites)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
