# Validation harness (issue 5, label validation): data-set discovery and
# rules, paper-claim verdicts (port vs legacy variant agreement), and the
# staleness check of reports/accuracy.md; accuracy_test.cpp: per data set and
# engine, the RMS verdicts and that every point outside its tolerance is
# explained and listed in the report; converge_test.cpp: `vlmfig converge` on
# every example, derivatives against AVL.
set(_w -Wall -Wextra -Wpedantic)
if(VLMFIG_WERROR)
  list(APPEND _w -Werror)
endif()
add_executable(validation_test validation_test.cpp accuracy_test.cpp converge_test.cpp)
target_link_libraries(validation_test PRIVATE vlmfig::tools GTest::gtest_main)
target_compile_options(validation_test PRIVATE ${_w})
target_compile_definitions(validation_test PRIVATE
  VLMFIG_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VLMFIG_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  VLMFIG_CLI="$<TARGET_FILE:vlmfig_cli>"
  VLMFIG_LEGACY="$<TARGET_FILE:vlmfig-legacy>")
add_dependencies(validation_test vlmfig-legacy vlmfig_cli)
# The report staleness test, the paper claims and the seven Accuracy* tests
# compute overlapping engine runs (the report is their union): run as one
# ctest test, one process, with one cached report::Runner
# (shared_runner.hpp), each run is computed once, not once per test (issue
# 24; the times are in the README's maintainer section). The gtest names and
# their failures still show in its output; run one alone with
# build/bin/validation_test --gtest_filter=NAME.
set(_shared "Report.CommittedReportIsCurrent:PaperClaims.*:Accuracy*")
gtest_discover_tests(validation_test TEST_FILTER "-${_shared}" PROPERTIES LABELS validation TIMEOUT 600
                     DISCOVERY_TIMEOUT 60)
add_test(NAME Validation.ReportClaimsAccuracy COMMAND validation_test --gtest_filter=${_shared})
set_tests_properties(Validation.ReportClaimsAccuracy PROPERTIES LABELS validation TIMEOUT 900)

# `cmake --build build --target report` regenerates reports/ (the one command).
add_custom_target(report
  COMMAND $<TARGET_FILE:vlmfig_cli> report --root ${PROJECT_SOURCE_DIR} --out ${PROJECT_SOURCE_DIR}/reports
  DEPENDS vlmfig_cli vlmfig-legacy
  COMMENT "Regenerating reports/accuracy.md"
  VERBATIM)

