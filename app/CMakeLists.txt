# app: the command line (argument parsing and one cmd_*.cpp per subcommand) on top of eval/.
# tiltwing_app holds everything but main() so tests and fuzzers can link it.
add_library(tiltwing_app
  cli.cpp
  commands.cpp
  cmd_batch.cpp
  cmd_plan.cpp
  cmd_run.cpp
  cmd_sim.cpp
  cmd_tune.cpp
  output_paths.cpp
  version.cpp
)
target_include_directories(tiltwing_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tiltwing_app PUBLIC tiltwing_eval PRIVATE ${TILTWING_NLOPT} tiltwing::glpk PkgConfig::LIBAV)
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS TILTWING_VERSION="${PROJECT_VERSION}")

add_executable(tiltwing main.cpp)
target_link_libraries(tiltwing PRIVATE tiltwing_app)
