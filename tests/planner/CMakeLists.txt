add_executable(planner_tests
  aerodynamics_test.cpp
  path_test.cpp
)
target_link_libraries(planner_tests PRIVATE tiltwing_planner tiltwing_sim GTest::gtest_main)
target_compile_definitions(planner_tests PRIVATE ${TILTWING_TEST_DEFS})
gtest_discover_tests(planner_tests DISCOVERY_TIMEOUT 60)
