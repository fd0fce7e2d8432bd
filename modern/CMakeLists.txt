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

# Every .cpp under src/ is part of the library (a new file needs no edit).
file(GLOB_RECURSE _lib_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(vlmfig ${_lib_sources})
add_library(vlmfig::vlmfig ALIAS vlmfig)
target_include_directories(vlmfig PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_include_directories(vlmfig SYSTEM PRIVATE ${VLMFIG_TOMLPP_INCLUDE_DIR} ${VLMFIG_LBFGSPP_INCLUDE_DIR})
target_compile_definitions(vlmfig PRIVATE TOML_HEADER_ONLY=1 TOML_EXCEPTIONS=1)
target_link_libraries(vlmfig PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_options(vlmfig PRIVATE ${VLMFIG_WARNINGS})
target_compile_features(vlmfig PUBLIC cxx_std_20)
# Optional: influence rows and wake stations in parallel (results identical).
option(VLMFIG_OPENMP "Parallel influence assembly with OpenMP when available" ON)
if(VLMFIG_OPENMP)
  find_package(OpenMP COMPONENTS CXX QUIET)
  if(OpenMP_CXX_FOUND)
    target_link_libraries(vlmfig PRIVATE OpenMP::OpenMP_CXX)
  endif()
endif()

# main.cpp plus one cmd_*.cpp per subcommand (each registers itself).
file(GLOB _cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/*.cpp)
add_executable(vlmfig_cli ${_cli_sources})
set_target_properties(vlmfig_cli PROPERTIES OUTPUT_NAME vlmfig)
target_link_libraries(vlmfig_cli PRIVATE vlmfig::vlmfig)
if(TARGET CLI11::CLI11)
  target_link_libraries(vlmfig_cli PRIVATE CLI11::CLI11)
endif()
target_compile_options(vlmfig_cli PRIVATE ${VLMFIG_WARNINGS})

# Exposed for tests (tests/unit, tests/crosscheck): where the examples live.
set(VLMFIG_EXAMPLES_DIR ${PROJECT_SOURCE_DIR}/examples CACHE INTERNAL "")

# ---- Install and CMake package (docs/cpp-api.md) ---------------------------
# `cmake --install build --prefix P` installs the library, the public headers,
# the tools (vlmfig, vlmfig-legacy) and P/lib/cmake/vlmfig/ so that another
# project can find_package(vlmfig) and link vlmfig::vlmfig. Public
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
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/vlmfig
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT vlmfig_development
  FILES_MATCHING PATTERN "*.hpp")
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
