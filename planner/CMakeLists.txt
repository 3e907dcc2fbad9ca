# planner: the paper's Algorithm 1. Depends on Eigen and the solvers only (never MuJoCo or OpenGL).
add_library(tiltwing_planner
  aerodynamics.cpp
  dc_decomposition.cpp
  initial_guess.cpp
  ipopt_status.cpp
  path.cpp
  path_mesh.cpp
  plan_csv.cpp
  plan_integrity.cpp
  planner.cpp
  planner_steps.cpp
  polynomial.cpp
  refinement.cpp
  refinement_nlp.cpp
  refine_step.cpp
  speed_profile.cpp
  speed_profile_cuts.cpp
  speed_profile_ipm.cpp
  speed_profile_lp.cpp
  speed_profile_nlp.cpp
  structured_ipm.cpp
  transition_dynamics.cpp
  tube_program.cpp
)
target_include_directories(tiltwing_planner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(tiltwing_planner PUBLIC tiltwing_common Eigen3::Eigen
  PRIVATE PkgConfig::IPOPT PkgConfig::CLP tiltwing::glpk ${TILTWING_NLOPT} Threads::Threads)
