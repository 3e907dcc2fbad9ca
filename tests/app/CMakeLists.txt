add_executable(app_tests
  cli_plan_test.cpp
  plan_scenarios_test.cpp
  scenario_test.cpp
)
target_link_libraries(app_tests PRIVATE tiltwing_app GTest::gtest_main)
target_compile_definitions(app_tests PRIVATE ${TILTWING_TEST_DEFS})
add_dependencies(app_tests tiltwing)
gtest_discover_tests(app_tests DISCOVERY_TIMEOUT 60)
