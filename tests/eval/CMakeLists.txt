# eval: the scenario reader, the checks gate and its JUnit report, the report pages, the shipped scenarios' plans
# libxml2 reads the JUnit reports and the report pages back (scripts/install-deps.sh: libxml2-dev)
find_package(LibXml2 REQUIRED)

add_executable(eval_tests
  batch_report_html_test.cpp
  checks_test.cpp
  run_report_test.cpp
  scenario_test.cpp
)
target_link_libraries(eval_tests PRIVATE tiltwing_eval tiltwing_test_support GTest::gtest_main LibXml2::LibXml2)
target_compile_definitions(eval_tests PRIVATE ${TILTWING_TEST_DEFS})
gtest_discover_tests(eval_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# whole planner runs of the shipped scenarios against the paper's claims (tens of seconds)
add_executable(scenario_plan_tests plan_scenarios_test.cpp)
target_link_libraries(scenario_plan_tests PRIVATE tiltwing_eval tiltwing_test_support GTest::gtest_main)
target_compile_definitions(scenario_plan_tests PRIVATE ${TILTWING_TEST_DEFS})
gtest_discover_tests(scenario_plan_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS slow)

# tiltwing batch and tune: sections, include, sampler, determinism, minimiser, tuning
add_executable(batch_tests batch_test.cpp)
target_link_libraries(batch_tests PRIVATE tiltwing_eval tiltwing_test_support GTest::gtest_main)
target_compile_definitions(batch_tests PRIVATE ${TILTWING_TEST_DEFS})
add_dependencies(batch_tests tiltwing)
gtest_discover_tests(batch_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)
