# Install test (label: install): installs the current build tree into a
# temporary prefix, builds examples/cpp-consumer against it with
# find_package(vlmfig) and checks the consumer's output against the CLI.
# Needs the library, vlmfig_cli and vlmfig-legacy built (cmake --build build).
add_test(NAME install.cpp_consumer
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -DCLI=$<TARGET_FILE:vlmfig_cli>
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
# The consumer's compile (Eigen, nlohmann::json headers) is most of the time.
set_tests_properties(install.cpp_consumer PROPERTIES LABELS install TIMEOUT 240 RUN_SERIAL TRUE)
