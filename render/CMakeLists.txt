# render: OSMesa off-screen rendering of the MuJoCo scene, H.264 video through libav, PNG figures.
# Owns OpenGL, OSMesa, libav and libpng; depends on sim/ only for the model loader.
add_library(tiltwing_render
  async_encoder.cpp
  batch_figures.cpp
  camera_rig.cpp
  figure_canvas.cpp
  figure_style.cpp
  figures.cpp
  flight_log.cpp
  flight_scenery.cpp
  frame_composer.cpp
  fxaa.cpp
  gl_context.cpp
  mj_error_scope.cpp
  png_writer.cpp
  progress_bar.cpp
  propellers.cpp
  scene_renderer.cpp
  strip_charts.cpp
  video_encoder.cpp
  video_renderer.cpp
  video_settings.cpp
)
target_include_directories(tiltwing_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tiltwing_render
  PUBLIC tiltwing_sim mujoco::mujoco
  PRIVATE PkgConfig::OSMESA PkgConfig::LIBAV PNG::PNG Threads::Threads)
