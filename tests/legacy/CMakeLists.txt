# Tests of the Fortran port (issue 2): the listed case under the checking
# build, namelist build == listed build to the bit, sanity trends, limits.
add_executable(legacy_port_test legacy_port_test.cpp)
target_link_libraries(legacy_port_test PRIVATE GTest::gtest_main)
target_compile_options(legacy_port_test PRIVATE -Wall -Wextra -Wpedantic
  $<$<BOOL:${VLMFIG_WERROR}>:-Werror>)
target_compile_definitions(legacy_port_test PRIVATE
  VLMFIG_LEGACY_LISTED="$<TARGET_FILE:vlmfig-legacy-listed>"
  VLMFIG_LEGACY="$<TARGET_FILE:vlmfig-legacy>"
  VLMFIG_LEGACY_LISTED_CHECK="$<TARGET_FILE:vlmfig-legacy-listed-check>"
  VLMFIG_LEGACY_CHECK="$<TARGET_FILE:vlmfig-legacy-check>"
  VLMFIG_LEGACY_ALT_WI="$<TARGET_FILE:vlmfig-legacy-alt-wi-node-i>"
  VLMFIG_LEGACY_ALT_VEC2R="$<TARGET_FILE:vlmfig-legacy-alt-vec2r-ii>"
  VLMFIG_LEGACY_ALT_FOUND="$<TARGET_FILE:vlmfig-legacy-alt-found-dabs>"
  VLMFIG_LEGACY_ALT_VPITCH="$<TARGET_FILE:vlmfig-legacy-alt-vpitch-ycp-i>"
  VLMFIG_LEGACY_CASES="${CMAKE_CURRENT_SOURCE_DIR}/cases")
add_dependencies(legacy_port_test vlmfig-legacy-listed vlmfig-legacy
  vlmfig-legacy-listed-check vlmfig-legacy-check vlmfig-legacy-alt-wi-node-i
  vlmfig-legacy-alt-vec2r-ii vlmfig-legacy-alt-found-dabs vlmfig-legacy-alt-vpitch-ycp-i)
gtest_discover_tests(legacy_port_test
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES LABELS legacy)

add_executable(leqt1f_shim_check leqt1f_shim_check.f ${CMAKE_CURRENT_SOURCE_DIR}/../../legacy_fortran/leqt1f_lapack.f)
set_target_properties(leqt1f_shim_check PROPERTIES LINKER_LANGUAGE Fortran
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  Fortran_COMPILER_LAUNCHER "${VLMFIG_FORTRAN_LAUNCHER}")
target_compile_options(leqt1f_shim_check PRIVATE -Wall ${VLMFIG_FORTRAN_CHECK})
find_package(LAPACK REQUIRED)
target_link_libraries(leqt1f_shim_check PRIVATE ${LAPACK_LIBRARIES})
add_dependencies(legacy_port_test leqt1f_shim_check)
target_compile_definitions(legacy_port_test PRIVATE
  VLMFIG_LEQT1F_CHECK="$<TARGET_FILE:leqt1f_shim_check>")

# Every -Wall warning of the port must be of a kind RESTORATION.md explains.
foreach(src TOO.FOR vlmfix.f vlmnml.f leqt1f_lapack.f vlmlib.f)
  add_test(NAME LegacyFortranWarnings.${src}
    COMMAND ${CMAKE_COMMAND} -D FC=${CMAKE_Fortran_COMPILER}
      -D SRC=${CMAKE_CURRENT_SOURCE_DIR}/../../legacy_fortran/${src}
      -D INC1=${CMAKE_CURRENT_SOURCE_DIR}/../../legacy_fortran/listed
      -D INC2=${CMAKE_CURRENT_SOURCE_DIR}/../../legacy_fortran
      -D LIST=${CMAKE_CURRENT_SOURCE_DIR}/../../legacy_fortran/documented_warnings.txt
      -P ${CMAKE_CURRENT_SOURCE_DIR}/fortran_warnings.cmake)
  set_tests_properties(LegacyFortranWarnings.${src} PROPERTIES LABELS legacy)
endforeach()

# The build's compiler launcher: a documented kind goes to the log and not to
# the console; any other kind is shown and fails the compile.
add_test(NAME LegacyFortranWarnings.LauncherHidesDocumentedAndFailsOnNewKind
  COMMAND ${CMAKE_COMMAND} -D FC=${CMAKE_Fortran_COMPILER}
    -D "LAUNCHER=${VLMFIG_FORTRAN_LAUNCHER}"
    -D WORK=${CMAKE_CURRENT_BINARY_DIR}/launcher_check
    -P ${CMAKE_CURRENT_SOURCE_DIR}/fortran_launcher_check.cmake)
set_tests_properties(LegacyFortranWarnings.LauncherHidesDocumentedAndFailsOnNewKind
  PROPERTIES LABELS legacy)

# The library build of the listed program (BM_ListedPort's port side) writes
# what the executable writes, to the bit, on a first and a repeated call.
add_executable(legacy_listed_lib_test legacy_listed_lib_test.cpp)
target_link_libraries(legacy_listed_lib_test PRIVATE vlmfig_legacy_listed_lib GTest::gtest_main)
target_compile_options(legacy_listed_lib_test PRIVATE -Wall -Wextra -Wpedantic
  $<$<BOOL:${VLMFIG_WERROR}>:-Werror>)
target_compile_definitions(legacy_listed_lib_test PRIVATE
  VLMFIG_LEGACY_LISTED="$<TARGET_FILE:vlmfig-legacy-listed>")
add_dependencies(legacy_listed_lib_test vlmfig-legacy-listed)
gtest_discover_tests(legacy_listed_lib_test
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  PROPERTIES LABELS legacy)
