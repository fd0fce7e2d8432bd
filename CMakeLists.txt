cmake_minimum_required(VERSION 3.25)
project(vlmfig VERSION 0.1.0 LANGUAGES CXX Fortran)

# One build for everything; ctest is the single test entry.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(VLMFIG_WERROR "Treat C++ warnings as errors (CI turns this on)" OFF)
option(VLMFIG_SANITIZE "Build C++ and Fortran with address,undefined sanitizers" OFF)
option(VLMFIG_BUILD_TESTS "Build the GoogleTest harness" ON)
option(VLMFIG_FUZZ "Build the libFuzzer targets (needs clang; see fuzz/)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

if(VLMFIG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(VLMFIG_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VLMFIG_FUZZ needs clang++ (libFuzzer)")
  endif()
  # Coverage instrumentation for everything the fuzzers reach.
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-fsanitize=fuzzer-no-link,address,undefined>)
  add_link_options($<$<LINK_LANGUAGE:CXX>:-fsanitize=address,undefined>)
endif()

enable_testing()

add_subdirectory(legacy_fortran)
add_subdirectory(modern)
# `vlmfig --version`: the project VERSION and the git revision at configure
# time (re-run cmake to refresh it), "unknown" outside a git checkout. Only
# the CLI sees the generated header, so a new revision rebuilds main.cpp and
# cmd_run.cpp alone.
find_package(Git QUIET)
set(VLMFIG_GIT_REVISION unknown)
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} describe --always --dirty
                  WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                  OUTPUT_VARIABLE _vlmfig_rev OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE _vlmfig_rev_rc ERROR_QUIET)
  if(_vlmfig_rev_rc EQUAL 0 AND NOT _vlmfig_rev STREQUAL "")
    set(VLMFIG_GIT_REVISION ${_vlmfig_rev})
  endif()
endif()
file(CONFIGURE OUTPUT ${CMAKE_BINARY_DIR}/generated/vlmfig_version.hpp
     CONTENT "#pragma once\n#define VLMFIG_VERSION \"@PROJECT_VERSION@\"\n#define VLMFIG_GIT_REVISION \"@VLMFIG_GIT_REVISION@\"\n"
     @ONLY)
target_include_directories(vlmfig_cli PRIVATE ${CMAKE_BINARY_DIR}/generated)
if(VLMFIG_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(VLMFIG_FUZZ)
  add_subdirectory(fuzz)
endif()
# Optional parts, each in its own folder with its own switches.
foreach(part bench python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
