# The Python package's tests: pytest run by ctest (label `python`), when the package is built.
if(NOT TILTWING_PYTHON_READY)
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest" RESULT_VARIABLE _tiltwing_no_pytest
  OUTPUT_QUIET ERROR_QUIET)
if(_tiltwing_no_pytest)
  message(STATUS "tiltwing Python tests: skipped (pytest not found for ${Python3_EXECUTABLE}: apt-get install python3-pytest)")
  return()
endif()

# no cache folder in the source tree; scratch files under TEST_TMPDIR when it is set (conftest.py)
add_test(NAME python_api
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_api PROPERTIES
  LABELS python
  TIMEOUT 300
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${TILTWING_PYTHON_DIR};TILTWING_SOURCE_DIR=${PROJECT_SOURCE_DIR};TILTWING_BINARY=$<TARGET_FILE:tiltwing>;TILTWING_PD_PLUGIN=$<TARGET_FILE:tiltwing_pd_controller>;MPLBACKEND=Agg")

# The set-up (scripts/build.sh, via scripts/link-python.sh) makes /usr/bin/python3 import this build's
# package without PYTHONPATH; these two check it, with PYTHONPATH removed. In the default suite: CI runs
# scripts/test.sh, which runs build.sh first; a build made with cmake alone fails them until
# scripts/link-python.sh is run (their message says so).
add_test(NAME python_import_setup
  COMMAND ${CMAKE_COMMAND} -E env --unset=PYTHONPATH
          ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_import.py ${TILTWING_PYTHON_DIR}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set(_tiltwing_example_out ${CMAKE_CURRENT_BINARY_DIR}/custom_controller_out)
add_test(NAME python_example_custom_controller
  COMMAND ${CMAKE_COMMAND} -E env --unset=PYTHONPATH
          ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_example.py
          ${PROJECT_SOURCE_DIR}/examples/custom_controller.py ${_tiltwing_example_out}
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python_import_setup python_example_custom_controller PROPERTIES
  LABELS python ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")
set_tests_properties(python_example_custom_controller PROPERTIES TIMEOUT 300 FIXTURES_REQUIRED tiltwing_import)
set_tests_properties(python_import_setup PROPERTIES FIXTURES_SETUP tiltwing_import)
