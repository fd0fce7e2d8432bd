# install_check.cmake - ctest install.python_module: install the component
# vlmfig_python into PREFIX and import it from there (no build-tree path).
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --component vlmfig_python --prefix ${PREFIX}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install of component vlmfig_python failed: ${err}")
endif()
set(ENV{PYTHONPATH} ${PREFIX}/${PYDIR})
execute_process(COMMAND ${PYTHON} -c
  "import vlmfig, os; print(vlmfig.__version__); print(os.path.realpath(vlmfig.__file__)); r = vlmfig.run({'wake': {'model': 'flat'}, 'flight': {'alpha_deg': 10.0}}); print(r['arrays']['CL'].shape)"
  WORKING_DIRECTORY ${PREFIX}  # not the build tree: python -c puts the cwd on sys.path
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(REAL_PATH ${PREFIX} real_prefix)
string(FIND "${out}" "${real_prefix}/" at)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^${VERSION}\n" OR at EQUAL -1 OR NOT out MATCHES "\\(1,\\)")
  message(FATAL_ERROR "installed module: exit ${rc}\n${out}\n${err}")
endif()
file(REMOVE_RECURSE ${PREFIX})
message(STATUS "installed python module: ok")
