# Benchmarks (docs/performance.md): built by default; `bash bench/run.sh`
# (or the target performance-report) regenerates reports/performance.md.
add_executable(vlmfig_perf_case perf_case.cpp)
target_link_libraries(vlmfig_perf_case PRIVATE vlmfig::vlmfig)
set(_bench_w -Wall -Wextra -Wpedantic)
if(VLMFIG_WERROR)
  list(APPEND _bench_w -Werror)
endif()
target_compile_options(vlmfig_perf_case PRIVATE ${_bench_w})

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(vlmfig_bench vlmfig_bench.cpp)
  # vlmfig_legacy_listed_lib: the port's listed program in-process (BM_ListedPort).
  target_link_libraries(vlmfig_bench PRIVATE vlmfig::vlmfig vlmfig_legacy_listed_lib benchmark::benchmark)
  target_compile_definitions(vlmfig_bench PRIVATE VLMFIG_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  target_compile_options(vlmfig_bench PRIVATE ${_bench_w})
  add_custom_target(performance-report
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run.sh ${CMAKE_BINARY_DIR}
    DEPENDS vlmfig_bench vlmfig_perf_case vlmfig_cli
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    USES_TERMINAL
    COMMENT "benchmarks -> reports/performance.md")
else()
  message(STATUS "Google Benchmark not found: vlmfig_bench not built")
endif()
