# GoogleTest harness. Each sub-folder registers its own tests with labels
# (unit, crosscheck, validation, legacy).
find_package(GTest REQUIRED)
include(GoogleTest)
foreach(sub legacy unit crosscheck validation robustness golden)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
