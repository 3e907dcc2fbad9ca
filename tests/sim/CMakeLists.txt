add_executable(sim_tests
  aero_callback_test.cpp
  aerodynamics_test.cpp
  aircraft_loader_test.cpp
  controller_registry_test.cpp
  model_perturbation_test.cpp
  mujoco_test_env.cpp
  paper_reference.cpp
  physics_check_test.cpp
  physics_residuals.cpp
  simulator_test.cpp
  tracking_metrics_test.cpp
  wind_test.cpp
)
target_link_libraries(sim_tests PRIVATE tiltwing_sim tiltwing_test_support GTest::gtest_main)
target_compile_definitions(sim_tests PRIVATE ${TILTWING_TEST_DEFS})
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# `tiltwing sim` end to end and the planner's scenarios replayed: runs the real binary
add_executable(sim_cli_tests
  cli_sim_test.cpp
  paper_reference.cpp
  physics_residuals.cpp
  scenario_replay_test.cpp
)
target_link_libraries(sim_cli_tests PRIVATE tiltwing_sim tiltwing_test_support nlohmann_json::nlohmann_json
  GTest::gtest_main)
target_compile_definitions(sim_cli_tests PRIVATE ${TILTWING_TEST_DEFS})
add_dependencies(sim_cli_tests tiltwing)
gtest_discover_tests(sim_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)
