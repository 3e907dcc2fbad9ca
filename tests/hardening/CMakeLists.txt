# hardening through the binary: bad input and faults (exit codes 2-5), SIGINT (130), reproducibility
add_executable(hardening_tests hardening_cli_test.cpp)
target_link_libraries(hardening_tests PRIVATE tiltwing_test_support GTest::gtest_main)
target_compile_definitions(hardening_tests PRIVATE ${TILTWING_TEST_DEFS})
add_dependencies(hardening_tests tiltwing)
gtest_discover_tests(hardening_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)
