# The example controller plugin: a shared library loaded by `controller: {type: plugin, ...}`.
add_library(tiltwing_pd_controller MODULE pd_controller.c)
target_include_directories(tiltwing_pd_controller PRIVATE ${PROJECT_SOURCE_DIR}/include)
set_target_properties(tiltwing_pd_controller PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF
  C_VISIBILITY_PRESET default)
