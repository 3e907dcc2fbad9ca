include(GoogleTest)

# source locations handed to tests, so they run from any working directory
set(TILTWING_TEST_DEFS
  TILTWING_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TILTWING_BINARY="$<TARGET_FILE:tiltwing>")

add_subdirectory(planner)
add_subdirectory(sim)
add_subdirectory(app)
add_subdirectory(render)
add_subdirectory(hardening)
