add_executable(planner_tests
  aerodynamics_test.cpp
  dc_decomposition_test.cpp
  path_test.cpp
  planner_steps_test.cpp
  refinement_test.cpp
  tube_program_test.cpp
  speed_profile_test.cpp
  structured_ipm_test.cpp
)
# IPOPT headers: speed_profile_test checks the TNLP callbacks directly
# eval: the structured solver's comparison reads the shipped scenarios (tests/support/meshed_scenario.h)
target_link_libraries(planner_tests PRIVATE tiltwing_planner tiltwing_sim tiltwing_eval tiltwing_scenario_support GTest::gtest_main
                      PkgConfig::IPOPT)
# CSDP: the independent SDP solver that checks the closed-form DC split (tests only)
find_path(CSDP_INCLUDE_DIR csdp/declarations.h REQUIRED)
find_library(CSDP_LIBRARY sdp REQUIRED)
target_include_directories(planner_tests PRIVATE ${CSDP_INCLUDE_DIR})
target_link_libraries(planner_tests PRIVATE ${CSDP_LIBRARY})
target_compile_definitions(planner_tests PRIVATE ${TILTWING_TEST_DEFS})
# the long solver comparisons (hundreds of generated programs, a whole refinement) are `slow`; the rest `unit`
set(TILTWING_PLANNER_SLOW "StructuredIpm.MatchesIpoptOnGeneratedTubePrograms:Refinement.CoarseForwardTransitionObeysTheDynamicsAndItsLimits")
gtest_discover_tests(planner_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-${TILTWING_PLANNER_SLOW}" PROPERTIES LABELS unit)
gtest_discover_tests(planner_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "${TILTWING_PLANNER_SLOW}" PROPERTIES LABELS slow)
