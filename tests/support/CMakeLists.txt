# what the solver comparisons of tests/planner and bench share: a scenario meshed with P1 solved, and the
# benchmarks' command line
add_library(tiltwing_scenario_support STATIC meshed_scenario.cpp bench_args.cpp)
target_link_libraries(tiltwing_scenario_support PUBLIC tiltwing_planner tiltwing_eval tiltwing_sim)
target_include_directories(tiltwing_scenario_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(tiltwing_scenario_support PRIVATE TILTWING_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
