# scripts/dask_batch.py on a LocalCluster: merged shards equal one batch, retry and failure paths; with the
# Python package built, tiltwing.batch(..., client=...) too. Skipped (exit 77) where python3-distributed
# is not installed.
set(_tiltwing_dask_args $<TARGET_FILE:tiltwing>)
if(TILTWING_PYTHON_READY)
  list(APPEND _tiltwing_dask_args --python ${TILTWING_PYTHON_DIR})
endif()
add_test(NAME dask_batch
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/dask_batch_test.py ${_tiltwing_dask_args})
set_tests_properties(dask_batch PROPERTIES LABELS cli SKIP_RETURN_CODE 77 TIMEOUT 300
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
