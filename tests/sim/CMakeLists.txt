add_executable(sim_tests
  aero_callback_test.cpp
  aerodynamics_test.cpp
  aircraft_loader_test.cpp
  cli_sim_test.cpp
  mujoco_test_env.cpp
  paper_reference.cpp
  physics_check_test.cpp
  simulator_test.cpp
  wind_test.cpp
)
target_link_libraries(sim_tests PRIVATE tiltwing_sim nlohmann_json::nlohmann_json GTest::gtest_main)
# the CLI tests run the real binary
add_dependencies(sim_tests tiltwing)
target_compile_definitions(sim_tests PRIVATE ${TILTWING_TEST_DEFS})
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60)
