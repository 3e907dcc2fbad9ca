# scripts/dask_batch.py on a LocalCluster: merged shards equal one batch, retry and failure paths.
# Skipped (exit 77) where python3-distributed is not installed.
add_test(NAME dask_batch
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/dask_batch_test.py $<TARGET_FILE:tiltwing>)
set_tests_properties(dask_batch PROPERTIES LABELS cli SKIP_RETURN_CODE 77 TIMEOUT 180)
