# ctest script: compile the port with -Wall (syntax and semantics only) and
# fail on any warning whose kind is not one of those RESTORATION.md (section
# 4, W-1..W-5) explains as required by faithfulness; the kinds are the
# patterns of legacy_fortran/documented_warnings.txt, the same list the build's
# compiler launcher (legacy_fortran/tools/fortran_warnings_filter.sh) uses.
# -D FC=gfortran -D SRC=.../TOO.FOR -D INC1=.../listed -D INC2=.../legacy_fortran
#   -D LIST=.../documented_warnings.txt
execute_process(
  COMMAND ${FC} -fsyntax-only -Wall -ffixed-form -ffixed-line-length-72
          -Werror=line-truncation -I${INC1} -I${INC2} ${SRC}
  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "gfortran failed on ${SRC}:\n${err}")
endif()
# CMake lists split on ";", which gfortran messages contain.
string(REPLACE ";" "," err "${err}")
string(REGEX MATCHALL "Warning: [^\n]*" warnings "${err}")
file(STRINGS ${LIST} lines)
set(allowed "")
foreach(line IN LISTS lines)
  if(line MATCHES "^W-[0-9]+\t(.+)$")
    list(APPEND allowed "${CMAKE_MATCH_1}")
  endif()
endforeach()
list(LENGTH allowed nallowed)
if(nallowed EQUAL 0)
  message(FATAL_ERROR "no warning patterns read from ${LIST}")
endif()
list(LENGTH warnings n)
set(bad "")
foreach(w IN LISTS warnings)
  set(ok FALSE)
  foreach(a IN LISTS allowed)
    if(w MATCHES "${a}")
      set(ok TRUE)
    endif()
  endforeach()
  if(NOT ok)
    string(APPEND bad "  ${w}\n")
  endif()
endforeach()
if(bad)
  message(FATAL_ERROR "undocumented gfortran warnings in ${SRC}:\n${bad}")
endif()
message(STATUS "${n} warnings, all of the kinds RESTORATION.md documents (W-1..W-5)")
