include(GoogleTest)

# source locations handed to tests, so they run from any working directory
set(TILTWING_TEST_DEFS
  TILTWING_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TILTWING_BINARY="$<TARGET_FILE:tiltwing>")

# tests/support/cli_harness.h (running the binary, reading its files back), included by its path from
# the source root; fuzz_regression_tests (tests/fuzz) links it too
add_library(tiltwing_test_support INTERFACE)
target_include_directories(tiltwing_test_support INTERFACE ${PROJECT_SOURCE_DIR})

add_subdirectory(common)
add_subdirectory(planner)
add_subdirectory(sim)
add_subdirectory(eval)
add_subdirectory(app)
add_subdirectory(render)
add_subdirectory(hardening)
add_subdirectory(python)  # pytest on the Python package, when it is built
add_subdirectory(dask)  # the Dask campaign script against one local batch, when distributed is installed
add_subdirectory(report)  # both report.html pages in headless Chromium (not in the sanitizer build)
