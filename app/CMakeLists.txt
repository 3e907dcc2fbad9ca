# app: the command line. tiltwing_app holds everything but main() so tests and fuzzers can link it.
add_library(tiltwing_app
  checks.cpp
  cli.cpp
  commands.cpp
  cmd_plan.cpp
  cmd_run.cpp
  cmd_sim.cpp
  interrupt_guard.cpp
  junit_report.cpp
  scenario.cpp
  scenario_render.cpp
  scenario_sim.cpp
  summary.cpp
  yaml_reader.cpp
)
target_include_directories(tiltwing_app PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tiltwing_app PUBLIC tiltwing_planner tiltwing_sim tiltwing_render yaml-cpp
  nlohmann_json::nlohmann_json Threads::Threads)

add_executable(tiltwing main.cpp)
target_link_libraries(tiltwing PRIVATE tiltwing_app)
