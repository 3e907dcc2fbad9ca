# The fuzzed input readers and the command-line parser (fuzz_inputs.cpp), shared by two users:
# - the normal suite replays every saved crash and hang under regressions/ (fuzz_regression_test);
# - with TILTWING_BUILD_FUZZ (clang, cmake --preset asan), the libFuzzer targets fuzz_scenario and
#   fuzz_plan_csv and fuzz_cli; scripts/fuzz.sh runs them for a bounded time from the seeds in corpus/.
add_library(tiltwing_fuzz_inputs STATIC fuzz_inputs.cpp)
target_link_libraries(tiltwing_fuzz_inputs PUBLIC tiltwing_app)
target_compile_definitions(tiltwing_fuzz_inputs PRIVATE TILTWING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(TILTWING_BUILD_TESTS)
  include(GoogleTest)
  add_executable(fuzz_regression_tests fuzz_regression_test.cpp)
  target_link_libraries(fuzz_regression_tests PRIVATE tiltwing_fuzz_inputs tiltwing_test_support GTest::gtest_main)
  target_compile_definitions(fuzz_regression_tests PRIVATE
    TILTWING_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}" TILTWING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(fuzz_regression_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endif()

if(TILTWING_BUILD_FUZZ)
  foreach(target fuzz_scenario fuzz_plan_csv fuzz_cli)
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE tiltwing_fuzz_inputs)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
