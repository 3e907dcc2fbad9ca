add_executable(render_tests
  flight_log_test.cpp
  fxaa_test.cpp
  scene_renderer_test.cpp
  video_encoder_test.cpp
  video_renderer_test.cpp
)
target_link_libraries(render_tests PRIVATE tiltwing_render tiltwing_test_support PkgConfig::LIBAV PNG::PNG GTest::gtest_main)
target_compile_definitions(render_tests PRIVATE ${TILTWING_TEST_DEFS})
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# a developer's viewer, built on request only: render_preview OUT_DIR [camera] [plan.csv sim.csv]
add_executable(render_preview EXCLUDE_FROM_ALL render_preview.cpp)
target_link_libraries(render_preview PRIVATE tiltwing_render)
target_compile_definitions(render_preview PRIVATE TILTWING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
