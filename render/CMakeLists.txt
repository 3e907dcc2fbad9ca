# render: OSMesa off-screen rendering of the MuJoCo scene, H.264 video through libav, PNG figures.
# Owns OpenGL, OSMesa, libav and libpng; depends on sim/ only for the model loader.
add_library(tiltwing_render
  flight_log.cpp
  gl_context.cpp
  mj_error_scope.cpp
  png_writer.cpp
  scene_renderer.cpp
  video_encoder.cpp
)
target_include_directories(tiltwing_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tiltwing_render
  PUBLIC tiltwing_sim mujoco::mujoco
  PRIVATE PkgConfig::OSMESA PkgConfig::LIBAV PNG::PNG Threads::Threads)
