# install_test.cmake - run by ctest (tests/install/CMakeLists.txt) with
# -DBUILD_DIR -DSOURCE_DIR -DWORK_DIR -DGENERATOR -DCXX_COMPILER -DCLI.
cmake_minimum_required(VERSION 3.20)

function(fail msg)
  message(FATAL_ERROR "install test: ${msg}")
endfunction()

function(run_checked)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " cmd "${ARGN}")
    fail("'${cmd}' exited with ${rc}\n${out}\n${err}")
  endif()
endfunction()

set(prefix ${WORK_DIR}/prefix)
set(consumer ${WORK_DIR}/consumer)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

# 1. Install the current build tree (nothing is rebuilt).
run_checked(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})

# 2. The installed layout.
include(GNUInstallDirs)
foreach(f bin/vlmfig bin/vlmfig-legacy include/vlmfig/analysis.hpp include/vlmfig/io/toml_reader.hpp
          include/vlmfig/io/writers.hpp)
  if(NOT EXISTS ${prefix}/${f})
    fail("${f} not installed")
  endif()
endforeach()
# Only the solver library and its headers: the tools' libraries (io, plot,
# report; docs/cpp-api.md) are not installed, nor are their headers.
foreach(f include/vlmfig/report/report.hpp include/vlmfig/plot/svg.hpp include/vlmfig/io/diff.hpp
          include/vlmfig/variants.hpp)
  if(EXISTS ${prefix}/${f})
    fail("${f} installed: a tool library's header (only the solver's are installed)")
  endif()
endforeach()
file(GLOB tool_libs ${prefix}/lib*/libvlmfig_*)
if(tool_libs)
  fail("tool libraries installed: ${tool_libs}")
endif()
file(GLOB cfg ${prefix}/lib*/cmake/vlmfig/vlmfigConfig.cmake)
file(GLOB cfgver ${prefix}/lib*/cmake/vlmfig/vlmfigConfigVersion.cmake)
file(GLOB targets ${prefix}/lib*/cmake/vlmfig/vlmfigTargets.cmake)
file(GLOB lib ${prefix}/lib*/libvlmfig.a ${prefix}/lib*/libvlmfig.so)
if(NOT cfg OR NOT cfgver OR NOT targets OR NOT lib)
  fail("package config, version file, targets file or library missing under ${prefix}/lib*")
endif()

# 3. Nothing private or build-tree specific in the exported interface:
#    no source/build path, no toml++, no -fopenmp compile option.
file(READ ${targets} exported)
foreach(bad "${SOURCE_DIR}" "${BUILD_DIR}" "toml" "-fopenmp" "vlmfig_io" "vlmfig_plot" "vlmfig_report")
  string(FIND "${exported}" "${bad}" at)
  if(NOT at EQUAL -1)
    fail("exported targets file mentions '${bad}' (private or build-tree detail leaked)")
  endif()
endforeach()

# 4. Configure and build the consumer against the prefix only.
run_checked(${CMAKE_COMMAND} -S ${SOURCE_DIR}/examples/cpp-consumer -B ${consumer} -G ${GENERATOR}
            -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_BUILD_TYPE=Release
            -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
file(STRINGS ${consumer}/CMakeCache.txt dir_line REGEX "^vlmfig_DIR:")
string(FIND "${dir_line}" "${prefix}/" at)
if(NOT at GREATER -1)
  fail("the consumer found vlmfig outside the test prefix: ${dir_line}")
endif()
run_checked(${CMAKE_COMMAND} --build ${consumer})

# 4b. All installed headers compile against the package alone (no private
#     dependency such as toml++, no header left out of the install). One
#     translation unit, to keep the test short; each header is included
#     twice (include guards).
set(hdrcheck ${WORK_DIR}/headers)
file(GLOB_RECURSE headers RELATIVE ${prefix}/include ${prefix}/include/vlmfig/*.hpp)
list(LENGTH headers nheaders)
if(nheaders LESS 10)
  fail("only ${nheaders} headers installed under ${prefix}/include/vlmfig")
endif()
set(tu "")
foreach(h IN LISTS headers)
  string(APPEND tu "#include <${h}>\n#include <${h}>\n")
endforeach()
file(WRITE ${hdrcheck}/all_headers.cpp "${tu}")
file(WRITE ${hdrcheck}/CMakeLists.txt
  "cmake_minimum_required(VERSION 3.20)\nproject(vlmfig_headers LANGUAGES CXX)\n"
  "find_package(vlmfig 0.1 REQUIRED)\nadd_library(headers OBJECT all_headers.cpp)\n"
  "target_link_libraries(headers PRIVATE vlmfig::vlmfig)\n")
run_checked(${CMAKE_COMMAND} -S ${hdrcheck} -B ${hdrcheck}/build -G ${GENERATOR}
            -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
run_checked(${CMAKE_COMMAND} --build ${hdrcheck}/build)

# 5. Same case, three ways: the consumer (library called directly), the
#    build tree's CLI and the installed CLI. All run the same library code
#    (read_case_file, analyze, write_json), so the JSON text must be equal
#    byte for byte (no tolerance) once the CLI's own header key is removed:
#    case_fingerprint, a hash of the case file's bytes, the case's title and
#    the [model] switches it ran with ("model"), all of which the CLI adds.
foreach(example free_air_sweep.toml flap_derivatives.toml)
  set(case ${SOURCE_DIR}/examples/${example})
  execute_process(COMMAND ${consumer}/vlmfig_consumer ${case} RESULT_VARIABLE rc OUTPUT_VARIABLE via_lib
                  ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    fail("vlmfig_consumer ${example} exited with ${rc}: ${err}")
  endif()
  foreach(cli ${CLI} ${prefix}/bin/vlmfig)
    execute_process(COMMAND ${cli} run ${case} --format json RESULT_VARIABLE rc OUTPUT_VARIABLE via_cli
                    ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      fail("${cli} run ${example} exited with ${rc}: ${err}")
    endif()
    string(REGEX REPLACE "\n  \"case_fingerprint\": \"[^\"]*\"," "" via_cli "${via_cli}")
    string(REGEX REPLACE "\n  \"title\": \"[^\"]*\"," "" via_cli "${via_cli}")
    string(REGEX REPLACE "\n  \"model\": {[^}]*}," "" via_cli "${via_cli}")
    if(NOT via_lib STREQUAL via_cli)
      fail("vlmfig_consumer and ${cli} differ on ${example}")
    endif()
  endforeach()
  string(FIND "${via_lib}" "\"schema\": \"vlmfig-result/1\"" at)
  if(at EQUAL -1)
    fail("consumer output of ${example} is not a vlmfig-result/1 document")
  endif()
endforeach()

# 6. A bad case: exit 2, the message names the key.
file(WRITE ${WORK_DIR}/bad.toml "[lattice]\nchordwise = 0\n")
execute_process(COMMAND ${consumer}/vlmfig_consumer ${WORK_DIR}/bad.toml RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
string(FIND "${err}" "lattice.chordwise" at)
if(NOT rc EQUAL 2 OR at EQUAL -1 OR NOT out STREQUAL "")
  fail("bad case: expected exit 2, no output and a message naming lattice.chordwise; got ${rc}: ${err}")
endif()

# 7. The installed tools work together: the installed vlmfig finds the
#    installed vlmfig-legacy next to it (--solver fortran).
execute_process(COMMAND ${prefix}/bin/vlmfig run ${SOURCE_DIR}/examples/listed_1990.toml --variant legacy
                        --solver fortran --format csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  fail("installed vlmfig --solver fortran exited with ${rc}: ${err}")
endif()
# The prefix holds a copy of the library and the tools (~150 MB with debug
# info): removed on success, kept for inspection on failure.
file(REMOVE_RECURSE ${prefix})
message(STATUS "install test: ok")
