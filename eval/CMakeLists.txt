# eval: the studies on top of planner, sim and render: the scenario file and its reader, the plan and
# sim stages, the Monte Carlo sampler, runner, metrics and report, the controller tuner and its
# derivative-free optimiser, the `checks:` gate and the JUnit writer. No command-line code.
add_library(tiltwing_eval
  batch_metrics.cpp
  batch_report.cpp
  batch_report_html.cpp
  batch_runner.cpp
  batch_sampler.cpp
  batch_settings.cpp
  batch_stage.cpp
  checks.cpp
  controller_tuner.cpp
  derivative_free.cpp
  html_page.cpp
  junit_report.cpp
  plan_stage.cpp
  run_report.cpp
  scenario.cpp
  scenario_batch.cpp
  scenario_render.cpp
  scenario_sim.cpp
  sim_stage.cpp
  summary.cpp
  svg_chart.cpp
  versions.cpp
  yaml_reader.cpp
)
target_include_directories(tiltwing_eval PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tiltwing_eval PUBLIC tiltwing_planner tiltwing_sim tiltwing_render yaml-cpp
  nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE ${TILTWING_NLOPT} tiltwing::glpk PkgConfig::LIBAV PkgConfig::IPOPT)

# `tiltwing --version` and the report page name the version they were made by
set_source_files_properties(versions.cpp PROPERTIES COMPILE_DEFINITIONS TILTWING_VERSION="${PROJECT_VERSION}")
