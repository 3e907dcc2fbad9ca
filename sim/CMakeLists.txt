# sim: the MuJoCo model, aerodynamic callbacks, wind and tracking control.
add_library(tiltwing_sim
  aircraft_loader.cpp
)
target_include_directories(tiltwing_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tiltwing_sim PUBLIC tiltwing_planner mujoco::mujoco)
