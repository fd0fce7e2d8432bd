# Lattice convergence of the reference variant (issue 12, label validation:
# fine lattices, seconds in a Release build, too slow for the sanitizer
# build's unit run): cosine and uniform lattices converge to the same limit,
# well conditioned.
set(_w -Wall -Wextra -Wpedantic)
if(VLMFIG_WERROR)
  list(APPEND _w -Werror)
endif()
add_executable(lattice_convergence_test lattice_convergence_test.cpp)
target_link_libraries(lattice_convergence_test PRIVATE vlmfig::vlmfig GTest::gtest_main)
target_compile_options(lattice_convergence_test PRIVATE ${_w})
gtest_discover_tests(lattice_convergence_test PROPERTIES LABELS validation TIMEOUT 900 DISCOVERY_TIMEOUT 60)

# Issue 22: flap derivatives on four lattices, the thin-aerofoil section
# (label validation: about a minute in a Release build).
add_executable(flap_convergence_test flap_convergence_test.cpp)
target_link_libraries(flap_convergence_test PRIVATE vlmfig::tools GTest::gtest_main)
target_compile_options(flap_convergence_test PRIVATE ${_w})
gtest_discover_tests(flap_convergence_test PROPERTIES LABELS validation TIMEOUT 900 DISCOVERY_TIMEOUT 60)
