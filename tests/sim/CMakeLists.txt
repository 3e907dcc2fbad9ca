add_executable(sim_tests
  aero_callback_test.cpp
  aerodynamics_test.cpp
  aircraft_loader_test.cpp
  controller_registry_test.cpp
  lq_horizon_test.cpp
  structured_horizon_test.cpp
  model_perturbation_test.cpp
  mpc_controller_test.cpp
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

# controller plugins: the shipped example, and test plugins that fail on purpose
foreach(kind WRONG_ABI NAN_OUTPUT FAIL_CREATE)
  string(TOLOWER ${kind} name)
  add_library(test_plugin_${name} MODULE bad_plugins.c)
  target_include_directories(test_plugin_${name} PRIVATE ${PROJECT_SOURCE_DIR}/include)
  target_compile_definitions(test_plugin_${name} PRIVATE ${kind})
  set_target_properties(test_plugin_${name} PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON)
endforeach()
set(TILTWING_PLUGIN_DEFS
  TILTWING_PD_PLUGIN="$<TARGET_FILE:tiltwing_pd_controller>"
  TILTWING_WRONG_ABI_PLUGIN="$<TARGET_FILE:test_plugin_wrong_abi>"
  TILTWING_NAN_PLUGIN="$<TARGET_FILE:test_plugin_nan_output>"
  TILTWING_FAIL_CREATE_PLUGIN="$<TARGET_FILE:test_plugin_fail_create>")
add_executable(plugin_tests plugin_controller_test.cpp paper_reference.cpp physics_residuals.cpp)
target_link_libraries(plugin_tests PRIVATE tiltwing_sim tiltwing_eval tiltwing_test_support nlohmann_json::nlohmann_json
  GTest::gtest_main)
target_compile_definitions(plugin_tests PRIVATE ${TILTWING_TEST_DEFS} ${TILTWING_PLUGIN_DEFS})
add_dependencies(plugin_tests tiltwing tiltwing_pd_controller test_plugin_wrong_abi test_plugin_nan_output
  test_plugin_fail_create)
gtest_discover_tests(plugin_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# the example plugin on forward_ci's plan, through the binary (plans first: several seconds)
add_executable(plugin_cli_tests plugin_forward_ci_test.cpp)
target_link_libraries(plugin_cli_tests PRIVATE tiltwing_test_support nlohmann_json::nlohmann_json GTest::gtest_main)
target_compile_definitions(plugin_cli_tests PRIVATE ${TILTWING_TEST_DEFS} ${TILTWING_PLUGIN_DEFS})
add_dependencies(plugin_cli_tests tiltwing tiltwing_pd_controller test_plugin_nan_output)
gtest_discover_tests(plugin_cli_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)
