# app: the command line. tiltwing_app holds everything but main() so tests and fuzzers can link it.
add_library(tiltwing_app
  batch_metrics.cpp
  batch_report.cpp
  batch_runner.cpp
  batch_sampler.cpp
  batch_settings.cpp
  batch_stage.cpp
  checks.cpp
  cli.cpp
  commands.cpp
  cmd_batch.cpp
  cmd_plan.cpp
  cmd_run.cpp
  cmd_sim.cpp
  cmd_tune.cpp
  controller_tuner.cpp
  derivative_free.cpp
  junit_report.cpp
  scenario.cpp
  scenario_batch.cpp
  scenario_render.cpp
  scenario_sim.cpp
  summary.cpp
  yaml_reader.cpp
)
target_include_directories(tiltwing_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tiltwing_app PUBLIC tiltwing_planner tiltwing_sim tiltwing_render yaml-cpp
  nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE ${TILTWING_NLOPT})

add_executable(tiltwing main.cpp)
target_link_libraries(tiltwing PRIVATE tiltwing_app)
