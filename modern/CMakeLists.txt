# vlmfig modern library and CLI.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 CONFIG QUIET)
find_path(VLMFIG_TOMLPP_INCLUDE_DIR toml++/toml.h REQUIRED)
find_path(VLMFIG_LBFGSPP_INCLUDE_DIR LBFGSpp/Param.h)  # L-BFGS of the flapping optimum twist
if(NOT VLMFIG_LBFGSPP_INCLUDE_DIR)
  message(FATAL_ERROR "LBFGSpp (LBFGS.h, LBFGSpp/) not found: install the Debian package liblbfgspp-dev (scripts/setup.sh)")
endif()

set(VLMFIG_WARNINGS -Wall -Wextra -Wpedantic)
if(VLMFIG_WERROR)
  list(APPEND VLMFIG_WARNINGS -Werror)
endif()

# ---- Libraries --------------------------------------------------------------
# Four layers, each linking only the layers below it (docs/cpp-api.md):
#   vlmfig         the solver: the physics (src/*.cpp) and the case-file
#                  reader and result writers (io/toml_reader, io/writers),
#                  the input/output contract of every front end. What
#                  find_package(vlmfig) users link.
#   vlmfig_io      the tools' files: diff, sweep journal, VTK views, the
#                  Fortran runner and its namelist, file helpers, and the
#                  validation-data reader (report/dataset.cpp).
#   vlmfig_plot    SVG figures (plot/).
#   vlmfig_report  the reports (report/) and the generated documentation
#                  tables (variants.cpp).
# A new file joins the library of its directory; the exceptions are listed
# here. tests/layers checks that no layer uses one above it (includes and
# link interface) and that the solver links and runs alone.
file(GLOB _solver_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
file(GLOB _io_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/io/*.cpp)
file(GLOB _plot_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/plot/*.cpp)
file(GLOB _report_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/report/*.cpp)
set(_case_format ${CMAKE_CURRENT_SOURCE_DIR}/src/io/toml_reader.cpp ${CMAKE_CURRENT_SOURCE_DIR}/src/io/writers.cpp)
set(_datasets ${CMAKE_CURRENT_SOURCE_DIR}/src/report/dataset.cpp)
set(_doc_tables ${CMAKE_CURRENT_SOURCE_DIR}/src/variants.cpp)
list(REMOVE_ITEM _solver_sources ${_doc_tables})
list(APPEND _solver_sources ${_case_format})
list(REMOVE_ITEM _io_sources ${_case_format})
list(APPEND _io_sources ${_datasets})
list(REMOVE_ITEM _report_sources ${_datasets})
list(APPEND _report_sources ${_doc_tables})

# Warnings, C++20 and, for a layer that parses TOML (vlmfig_layer(T TOML)),
# the private toml++ include path and definitions.
function(vlmfig_layer target)
  target_compile_options(${target} PRIVATE ${VLMFIG_WARNINGS})
  target_compile_features(${target} PUBLIC cxx_std_20)
  if("TOML" IN_LIST ARGN)
    target_include_directories(${target} SYSTEM PRIVATE ${VLMFIG_TOMLPP_INCLUDE_DIR})
    target_compile_definitions(${target} PRIVATE TOML_HEADER_ONLY=1 TOML_EXCEPTIONS=1)
  endif()
endfunction()

add_library(vlmfig ${_solver_sources})
add_library(vlmfig::vlmfig ALIAS vlmfig)
target_include_directories(vlmfig PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_include_directories(vlmfig SYSTEM PRIVATE ${VLMFIG_LBFGSPP_INCLUDE_DIR})  # flapping.cpp
target_link_libraries(vlmfig PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
vlmfig_layer(vlmfig TOML)  # the case reader, [flapping]
# The reference variant's LU from a LAPACK provider (solver.hpp): OpenBLAS
# when installed (scripts/setup.sh installs it; its LAPACK is in
# libopenblas), else the system's LAPACK, else Eigen's LU alone. The legacy
# variant always runs Eigen's LU. docs/performance.md has the measurements.
option(VLMFIG_LAPACK_LU "Reference-variant LU through LAPACK (OpenBLAS preferred)" ON)
if(VLMFIG_LAPACK_LU)
  find_library(VLMFIG_OPENBLAS_LIBRARY NAMES openblas)
  if(VLMFIG_OPENBLAS_LIBRARY)
    target_link_libraries(vlmfig PRIVATE ${VLMFIG_OPENBLAS_LIBRARY})
    get_filename_component(_lapack_name ${VLMFIG_OPENBLAS_LIBRARY} NAME)
  else()
    find_package(LAPACK QUIET)
    if(LAPACK_FOUND)
      target_link_libraries(vlmfig PRIVATE ${LAPACK_LIBRARIES})
      list(GET LAPACK_LIBRARIES 0 _lapack_first)
      get_filename_component(_lapack_name ${_lapack_first} NAME)
      message(STATUS "vlmfig: OpenBLAS not found (libopenblas-dev); the reference LU uses ${LAPACK_LIBRARIES}")
    else()
      message(WARNING "vlmfig: no LAPACK found; the reference variant falls back to Eigen's LU (slower, docs/performance.md)")
    endif()
  endif()
  if(VLMFIG_OPENBLAS_LIBRARY OR LAPACK_FOUND)
    target_compile_definitions(vlmfig PRIVATE VLMFIG_HAVE_LAPACK VLMFIG_LAPACK_NAME="${_lapack_name}")
    message(STATUS "vlmfig: reference-variant LU through LAPACK (${_lapack_name})")
  endif()
endif()
# Optional: influence rows and wake stations in parallel (results identical).
option(VLMFIG_OPENMP "Parallel influence assembly with OpenMP when available" ON)
if(VLMFIG_OPENMP)
  find_package(OpenMP COMPONENTS CXX QUIET)
  if(OpenMP_CXX_FOUND)
    target_link_libraries(vlmfig PRIVATE OpenMP::OpenMP_CXX)
  endif()
endif()

# The tools' libraries: static, linked into the programs and the tests, not
# installed (no stable API; docs/cpp-api.md).
add_library(vlmfig_io STATIC ${_io_sources})
target_link_libraries(vlmfig_io PUBLIC vlmfig)
vlmfig_layer(vlmfig_io TOML)  # validation_data/*/dataset.toml
add_library(vlmfig_plot STATIC ${_plot_sources})
target_link_libraries(vlmfig_plot PUBLIC vlmfig_io)
vlmfig_layer(vlmfig_plot)
add_library(vlmfig_report STATIC ${_report_sources})
target_link_libraries(vlmfig_report PUBLIC vlmfig_io)
vlmfig_layer(vlmfig_report TOML)  # the report's case files
# Each public header belongs to the layer of its source (include/vlmfig/X.hpp
# and src/X.cpp); a header without a source belongs to the solver. Only the
# solver's headers are installed. tests/layers reads the same lists.
file(GLOB_RECURSE _headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/vlmfig/*.hpp)
foreach(_layer solver io plot report)
  set(_${_layer}_headers "")
endforeach()
foreach(_h IN LISTS _headers)
  file(RELATIVE_PATH _rel ${CMAKE_CURRENT_SOURCE_DIR}/include/vlmfig ${_h})
  string(REGEX REPLACE "\\.hpp$" ".cpp" _src ${CMAKE_CURRENT_SOURCE_DIR}/src/${_rel})
  set(_owner solver)
  foreach(_layer io plot report)
    if(_src IN_LIST _${_layer}_sources)
      set(_owner ${_layer})
    endif()
  endforeach()
  if(_owner STREQUAL "solver" AND NOT _src IN_LIST _solver_sources AND _rel MATCHES "/")
    message(FATAL_ERROR "${_h}: a header in a tool directory without a source of its own; "
                        "give it one or assign its layer in modern/CMakeLists.txt")
  endif()
  list(APPEND _${_owner}_headers ${_h})
endforeach()
set(_layer_list "")
foreach(_layer solver io plot report)
  if(_layer STREQUAL "solver")
    set(_t vlmfig)
  else()
    set(_t vlmfig_${_layer})
  endif()
  string(APPEND _layer_list "set(LAYER_${_t}_FILES \"${_${_layer}_sources};${_${_layer}_headers}\")\n"
                            "set(LAYER_${_t}_LINKS \"$<TARGET_PROPERTY:${_t},LINK_LIBRARIES>;"
                            "$<TARGET_PROPERTY:${_t},INTERFACE_LINK_LIBRARIES>\")\n")
endforeach()
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/layers.cmake CONTENT "${_layer_list}")
set(VLMFIG_LAYERS_FILE ${CMAKE_BINARY_DIR}/layers.cmake CACHE INTERNAL "")

# Everything the CLI and the tests of the tools link.
add_library(vlmfig_tools INTERFACE)
target_link_libraries(vlmfig_tools INTERFACE vlmfig_report vlmfig_plot vlmfig_io vlmfig)
add_library(vlmfig::tools ALIAS vlmfig_tools)

# main.cpp plus one cmd_*.cpp per subcommand (each registers itself).
file(GLOB _cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(vlmfig_cli ${_cli_sources})
set_target_properties(vlmfig_cli PROPERTIES OUTPUT_NAME vlmfig)
target_link_libraries(vlmfig_cli PRIVATE vlmfig::tools)
if(TARGET CLI11::CLI11)
  target_link_libraries(vlmfig_cli PRIVATE CLI11::CLI11)
endif()
target_compile_options(vlmfig_cli PRIVATE ${VLMFIG_WARNINGS})

# Exposed for tests (tests/unit, tests/crosscheck): where the examples live.
set(VLMFIG_EXAMPLES_DIR ${PROJECT_SOURCE_DIR}/examples CACHE INTERNAL "")

# ---- Install and CMake package (docs/cpp-api.md) ---------------------------
# `cmake --install build --prefix P` installs the solver library, its public
# headers (_solver_headers), the tools (vlmfig, vlmfig-legacy) and
# P/lib/cmake/vlmfig/ so that another project can find_package(vlmfig) and
# link vlmfig::vlmfig. The tools' libraries are not installed. Public
# dependencies: Eigen3 and nlohmann_json (headers use them; the config finds
# them). toml++ is private (an include path and definitions of the library's
# own sources, not exported). OpenMP is private too: a static library only
# carries $<LINK_ONLY:OpenMP::OpenMP_CXX> (libgomp at link time, no -fopenmp
# for the consumer's sources), so the config finds OpenMP only when the
# library was built with it.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
target_include_directories(vlmfig PUBLIC $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set(VLMFIG_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/vlmfig)
install(TARGETS vlmfig EXPORT vlmfigTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT vlmfig_development
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT vlmfig_development
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT vlmfig_development)
foreach(_h IN LISTS _solver_headers)
  file(RELATIVE_PATH _rel ${CMAKE_CURRENT_SOURCE_DIR}/include ${_h})
  get_filename_component(_dir ${_rel} DIRECTORY)
  install(FILES ${_h} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/${_dir} COMPONENT vlmfig_development)
endforeach()
# The tools side by side: `vlmfig run --solver fortran` finds vlmfig-legacy
# next to itself.
install(TARGETS vlmfig_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT vlmfig_tools)
if(TARGET vlmfig-legacy)
  install(TARGETS vlmfig-legacy RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT vlmfig_tools)
endif()
install(EXPORT vlmfigTargets NAMESPACE vlmfig:: FILE vlmfigTargets.cmake
  DESTINATION ${VLMFIG_INSTALL_CMAKEDIR} COMPONENT vlmfig_development)
if(VLMFIG_OPENMP AND OpenMP_CXX_FOUND)
  set(VLMFIG_CONFIG_NEEDS_OPENMP ON)
else()
  set(VLMFIG_CONFIG_NEEDS_OPENMP OFF)
endif()
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/vlmfigConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/vlmfigConfig.cmake
  INSTALL_DESTINATION ${VLMFIG_INSTALL_CMAKEDIR})
# 0.x: a minor version may change the API.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/vlmfigConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/vlmfigConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/vlmfigConfigVersion.cmake
  DESTINATION ${VLMFIG_INSTALL_CMAKEDIR} COMPONENT vlmfig_development)
