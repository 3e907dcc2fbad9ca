# render: OSMesa off-screen rendering, video encoding and figures (placeholder until its issue).
add_library(tiltwing_render INTERFACE)
target_link_libraries(tiltwing_render INTERFACE tiltwing_sim)
