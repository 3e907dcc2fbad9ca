# common: the formatting helper, the decimal parser and the bounded file reader (atomic files and cancellation are exercised through the commands)
add_executable(common_tests format_test.cpp decimal_number_test.cpp)
target_link_libraries(common_tests PRIVATE tiltwing_common GTest::gtest_main)
gtest_discover_tests(common_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
