# sim: the MuJoCo model, aerodynamic callbacks, wind and tracking control.
add_library(tiltwing_sim
  aero_callback.cpp
  aerodynamics.cpp
  aircraft_indices.cpp
  aircraft_loader.cpp
  controller_registry.cpp
  model_check.cpp
  model_perturbation.cpp
  mpc_controller.cpp
  mujoco_messages.cpp
  open_loop_controller.cpp
  plan_consistency.cpp
  plan_linearisation.cpp
  plan_reference.cpp
  plugin_controller.cpp
  sim_log.cpp
  simulator.cpp
  tracking_controller.cpp
  tracking_metrics.cpp
  tube_excursion.cpp
  tvlqr_controller.cpp
  wind.cpp
)
target_include_directories(tiltwing_sim PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(tiltwing_sim PUBLIC tiltwing_planner mujoco::mujoco ${CMAKE_DL_LIBS})
