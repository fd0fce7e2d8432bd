# The tutorial (docs/tutorial.md): its ```sh tutorial blocks run against the
# built CLI, and the committed figures/tables under docs/tutorial/ must be
# what they produce, and the numbers its prose quotes must be what the runs give
# (tests/tutorial/check_prose.py; label tutorial; about 30 s on 2 cores).
find_program(VLMFIG_BASH bash)
if(VLMFIG_BASH)
  add_test(NAME tutorial_commands_and_figures
           COMMAND ${VLMFIG_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/run_tutorial.sh ${PROJECT_SOURCE_DIR}
                   $<TARGET_FILE_DIR:vlmfig_cli>)
  # Its scratch copy under the build tree (tests write nothing to /tmp).
  set_tests_properties(tutorial_commands_and_figures PROPERTIES LABELS tutorial TIMEOUT 300
                       ENVIRONMENT "TMPDIR=${CMAKE_BINARY_DIR}/tests/scratch")
endif()
