# ctest script: the Fortran port's compiler launcher
# (legacy_fortran/tools/fortran_warnings_filter.sh) must (1) keep a warning of
# a documented kind off the console but in the object's .warnings.log, and
# (2) show a warning of any other kind and fail the compile, leaving no object.
# -D FC=gfortran -D LAUNCHER=<launcher command list> -D WORK=<scratch dir in the build tree>
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
# W-3, the listing's style: two DO loops ending on one CONTINUE.
set(shared_do "      PROGRAM T\n      DO 10 I=1,2\n      DO 10 J=1,2\n      PRINT *, I, J\n   10 CONTINUE\n")
file(WRITE ${WORK}/documented.f "${shared_do}      END\n")
# The same plus an unused label: a kind RESTORATION.md does not document.
file(WRITE ${WORK}/new_kind.f "${shared_do}   20 CONTINUE\n      END\n")

execute_process(COMMAND ${LAUNCHER} ${FC} -c -Wall -ffixed-form ${WORK}/documented.f
                        -o ${WORK}/documented.o
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err STREQUAL "" OR NOT EXISTS ${WORK}/documented.o)
  message(FATAL_ERROR "documented kind: rc=${rc}, console:\n${err}")
endif()
file(READ ${WORK}/documented.o.warnings.log log)
if(NOT log MATCHES "Shared DO termination label")
  message(FATAL_ERROR "documented kind missing from the log:\n${log}")
endif()

execute_process(COMMAND ${LAUNCHER} ${FC} -c -Wall -ffixed-form ${WORK}/new_kind.f
                        -o ${WORK}/new_kind.o
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0 OR EXISTS ${WORK}/new_kind.o)
  message(FATAL_ERROR "a new warning kind did not fail the compile (rc=${rc})")
endif()
if(NOT err MATCHES "Label 20 at \\(1\\) defined but not used" OR NOT err MATCHES "not documented")
  message(FATAL_ERROR "the new kind is not shown on the console:\n${err}")
endif()
if(err MATCHES "Shared DO termination")
  message(FATAL_ERROR "a documented kind reached the console:\n${err}")
endif()
file(REMOVE_RECURSE ${WORK})
message(STATUS "documented kind logged and hidden; new kind shown and fatal")
