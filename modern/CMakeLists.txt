# vlmfig modern library and CLI.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 CONFIG QUIET)
find_path(VLMFIG_TOMLPP_INCLUDE_DIR toml++/toml.h REQUIRED)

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
target_include_directories(vlmfig SYSTEM PRIVATE ${VLMFIG_TOMLPP_INCLUDE_DIR})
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
