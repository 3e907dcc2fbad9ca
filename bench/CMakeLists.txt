# benchmarks (Google Benchmark and the planner scaling table)

# render: end-to-end video fps at 1280x720 beside bare mjr_render + mjr_readPixels
add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE tiltwing_render benchmark::benchmark)
target_compile_definitions(render_bench PRIVATE TILTWING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# sim: steps per second of the full model with aerodynamics and controller beside bare stepping
add_executable(sim_bench sim_bench.cpp)
target_link_libraries(sim_bench PRIVATE tiltwing_sim)
target_compile_definitions(sim_bench PRIVATE TILTWING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# mpc: solve times of the receding-horizon controller next to tvlqr on a plan (PLAN.csv argument)
add_executable(mpc_bench mpc_bench.cpp)
target_link_libraries(mpc_bench PRIVATE tiltwing_sim)
target_compile_definitions(mpc_bench PRIVATE TILTWING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# planner: Algorithm 1's stage times for N = 250 ... 8000 (the scaling table of the planner issue)
add_executable(planner_bench planner_bench.cpp)
target_link_libraries(planner_bench PRIVATE tiltwing_app tiltwing_scenario_support)
target_compile_definitions(planner_bench PRIVATE TILTWING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# batch: Monte Carlo samples per second on 1 and 2 threads (tiltwing batch's thread pool)
add_executable(batch_bench batch_bench.cpp)
target_link_libraries(batch_bench PRIVATE tiltwing_app)
target_compile_definitions(batch_bench PRIVATE TILTWING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# P1: the backends' wall time on the level forward problem for N = 1000 ... 10000
add_executable(speed_profile_bench speed_profile_bench.cpp)
target_link_libraries(speed_profile_bench PRIVATE tiltwing_planner)

# P2: IPOPT against the structured interior point on a scenario's own programs, and where the structured
# solver's time per iteration goes
add_executable(tube_solver_bench tube_solver_bench.cpp)
target_link_libraries(tube_solver_bench PRIVATE tiltwing_app tiltwing_scenario_support PkgConfig::IPOPT)
target_compile_definitions(tube_solver_bench PRIVATE TILTWING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
