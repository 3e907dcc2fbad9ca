# eval: the scenario reader, the checks gate and its JUnit report, the shipped scenarios' plans
# libxml2 reads the JUnit reports back (scripts/install-deps.sh: libxml2-dev)
find_package(LibXml2 REQUIRED)

add_executable(eval_tests
  checks_test.cpp
  plan_scenarios_test.cpp
  scenario_test.cpp
)
target_link_libraries(eval_tests PRIVATE tiltwing_eval tiltwing_test_support GTest::gtest_main LibXml2::LibXml2)
target_compile_definitions(eval_tests PRIVATE ${TILTWING_TEST_DEFS})
gtest_discover_tests(eval_tests DISCOVERY_TIMEOUT 60)

# tiltwing batch and tune: sections, include, sampler, determinism, minimiser, tuning
add_executable(batch_tests batch_test.cpp)
target_link_libraries(batch_tests PRIVATE tiltwing_eval tiltwing_test_support GTest::gtest_main)
target_compile_definitions(batch_tests PRIVATE ${TILTWING_TEST_DEFS})
add_dependencies(batch_tests tiltwing)
gtest_discover_tests(batch_tests DISCOVERY_TIMEOUT 60)
