# the command line end to end: tiltwing plan and run, their outputs and exit codes
find_package(LibXml2 REQUIRED)

add_executable(app_tests
  cli_plan_test.cpp
  cli_run_test.cpp
)
target_link_libraries(app_tests PRIVATE tiltwing_app tiltwing_test_support GTest::gtest_main PkgConfig::LIBAV PNG::PNG
  LibXml2::LibXml2)
target_compile_definitions(app_tests PRIVATE ${TILTWING_TEST_DEFS}
  TILTWING_FAKE_OSMESA="$<TARGET_FILE:fake_osmesa_fail>")
add_dependencies(app_tests tiltwing fake_osmesa_fail)
gtest_discover_tests(app_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

# an OSMesa that cannot create a context, preloaded by cli_run_test.cpp to reach the GL failure path
add_library(fake_osmesa_fail SHARED fake_osmesa_fail.cpp)
