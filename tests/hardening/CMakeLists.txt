# hardening through the binary: bad input and faults (exit codes 2-5), SIGINT (130), reproducibility
add_executable(hardening_tests hardening_cli_test.cpp)
target_link_libraries(hardening_tests PRIVATE tiltwing_test_support GTest::gtest_main)
target_compile_definitions(hardening_tests PRIVATE ${TILTWING_TEST_DEFS})
add_dependencies(hardening_tests tiltwing)
gtest_discover_tests(hardening_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

# the output side: the folder lock, colliding and unusable output paths, bounded frame counts,
# SIGHUP / SIGPIPE / SIGXFSZ, stale outputs of an earlier run
add_executable(output_hardening_tests output_hardening_test.cpp)
target_link_libraries(output_hardening_tests PRIVATE tiltwing_test_support GTest::gtest_main)
target_compile_definitions(output_hardening_tests PRIVATE ${TILTWING_TEST_DEFS})
add_dependencies(output_hardening_tests tiltwing)
gtest_discover_tests(output_hardening_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)
# hostile inputs, second round: self-contradicting plans, escaping names, size limits, parser messages
add_executable(input_hardening_tests input_hardening_test.cpp)
target_link_libraries(input_hardening_tests PRIVATE tiltwing_test_support GTest::gtest_main)
target_compile_definitions(input_hardening_tests PRIVATE ${TILTWING_TEST_DEFS})
add_dependencies(input_hardening_tests tiltwing)
gtest_discover_tests(input_hardening_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)
