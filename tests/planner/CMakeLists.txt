add_executable(planner_tests
  aerodynamics_test.cpp
  path_test.cpp
  speed_profile_test.cpp
)
# IPOPT headers: speed_profile_test checks the TNLP callbacks directly
target_link_libraries(planner_tests PRIVATE tiltwing_planner tiltwing_sim GTest::gtest_main PkgConfig::IPOPT)
target_compile_definitions(planner_tests PRIVATE ${TILTWING_TEST_DEFS})
gtest_discover_tests(planner_tests DISCOVERY_TIMEOUT 60)
