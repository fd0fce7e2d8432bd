# Python bindings: the pybind11 module `vlmfig` (docs/python.md).
# Built when pybind11 (CONFIG package) and a Python 3 interpreter with its
# headers and NumPy are found; skipped with a message otherwise
# (scripts/setup.sh installs pybind11-dev python3-dev python3-numpy).
option(VLMFIG_PYTHON "Build the Python module vlmfig when pybind11 is found" ON)
if(NOT VLMFIG_PYTHON)
  return()
endif()

# The interpreter: Python_EXECUTABLE if given, else the first python3 (PATH
# first, then /usr/bin) that has its C headers and imports numpy; a pyenv or
# venv python without NumPy would build a module its tests cannot import.
if(NOT Python_EXECUTABLE)
  find_program(_vlmfig_py_path NAMES python3 NO_CACHE)
  foreach(cand IN ITEMS ${_vlmfig_py_path} /usr/bin/python3)
    if(EXISTS "${cand}")
      execute_process(
        COMMAND "${cand}" -c "import numpy, sysconfig, os, sys; sys.exit(0 if os.path.exists(os.path.join(sysconfig.get_paths()['include'], 'Python.h')) else 1)"
        RESULT_VARIABLE _vlmfig_py_ok OUTPUT_QUIET ERROR_QUIET)
      if(_vlmfig_py_ok EQUAL 0)
        set(Python_EXECUTABLE "${cand}" CACHE FILEPATH "Python interpreter of the vlmfig module")
        break()
      endif()
    endif()
  endforeach()
endif()
if(NOT Python_EXECUTABLE)
  message(STATUS "vlmfig python: skipped (no python3 with headers and numpy; scripts/setup.sh installs them)")
  return()
endif()

find_package(Python 3.8 COMPONENTS Interpreter Development.Module QUIET)
if(NOT Python_FOUND)
  message(STATUS "vlmfig python: skipped (Python development files not found for ${Python_EXECUTABLE})")
  return()
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "vlmfig python: skipped (pybind11 not found; apt-get install pybind11-dev)")
  return()
endif()
message(STATUS "vlmfig python: module with pybind11 ${pybind11_VERSION}, ${Python_EXECUTABLE}")

# The static library goes into a shared module: position-independent code.
set_property(TARGET vlmfig PROPERTY POSITION_INDEPENDENT_CODE ON)

pybind11_add_module(vlmfig_python MODULE vlmfig_module.cpp)
set_target_properties(vlmfig_python PROPERTIES
  OUTPUT_NAME vlmfig
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(vlmfig_python PRIVATE vlmfig::vlmfig)
target_compile_definitions(vlmfig_python PRIVATE VLMFIG_VERSION="${PROJECT_VERSION}"
  VLMFIG_PYTHON_EXECUTABLE="${Python_EXECUTABLE}" VLMFIG_PYTHON_VERSION="${Python_VERSION}")
set(_vlmfig_py_warnings -Wall -Wextra -Wpedantic)
if(VLMFIG_WERROR)
  list(APPEND _vlmfig_py_warnings -Werror)
endif()
target_compile_options(vlmfig_python PRIVATE ${_vlmfig_py_warnings})

# `cmake --install` puts the module into P/<VLMFIG_PYTHON_INSTALL_DIR>
# (component vlmfig_python); PYTHONPATH=that directory imports it.
include(GNUInstallDirs)
set(VLMFIG_PYTHON_INSTALL_DIR
  "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages"
  CACHE STRING "Install directory of the Python module, relative to the prefix")
install(TARGETS vlmfig_python LIBRARY DESTINATION ${VLMFIG_PYTHON_INSTALL_DIR} COMPONENT vlmfig_python)

if(VLMFIG_BUILD_TESTS)
  add_test(NAME python.vlmfig
    COMMAND ${Python_EXECUTABLE} -m unittest discover -v -s ${CMAKE_CURRENT_SOURCE_DIR}/tests -p "test_*.py")
  set_tests_properties(python.vlmfig PROPERTIES
    LABELS "unit;python"
    TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;VLMFIG_CLI=$<TARGET_FILE:vlmfig_cli>;VLMFIG_EXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples;OMP_NUM_THREADS=1")
  # The installed module imports from the prefix alone.
  add_test(NAME install.python_module
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install_check
      -DPYDIR=${VLMFIG_PYTHON_INSTALL_DIR} -DPYTHON=${Python_EXECUTABLE} -DVERSION=${PROJECT_VERSION}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/install_check.cmake)
  set_tests_properties(install.python_module PROPERTIES LABELS "install;python" TIMEOUT 60)
endif()
