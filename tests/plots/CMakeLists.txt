# Every SVG the CLI writes for the example cases stays inside its picture
# (tests/plots/check_svg.py: texts and elements inside the viewBox, no two
# texts overlapping). Label plots; about a minute on 2 cores.
find_program(VLMFIG_BASH bash)
find_program(VLMFIG_PYTHON3 python3)
if(VLMFIG_BASH AND VLMFIG_PYTHON3)
  add_test(NAME plots_inside_their_picture
           COMMAND ${VLMFIG_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/run_plot_check.sh ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE_DIR:vlmfig_cli> ${CMAKE_BINARY_DIR}/tests/scratch)
  set_tests_properties(plots_inside_their_picture PROPERTIES LABELS "plots;unit" TIMEOUT 600)
endif()
