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
