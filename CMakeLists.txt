cmake_minimum_required(VERSION 3.22)
project(tiltwing VERSION 0.1.0 LANGUAGES C CXX)

# Release by default: the planner is numerically heavy and benchmarks are meaningless otherwise.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(TILTWING_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TILTWING_BUILD_TESTS "Build the test suite" ON)
option(TILTWING_BUILD_BENCH "Build the benchmarks" ON)
option(TILTWING_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)

add_compile_options(-Wall -Wextra)
if(TILTWING_SANITIZE OR TILTWING_BUILD_FUZZ)
  # any undefined behaviour aborts (a test failure, a fuzzer crash); suppressions: tests/sanitizers/
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # g++'s 'undefined' leaves out double-to-integer overflow (clang's includes it): the cast of a
    # value read from a scenario is exactly where that bites
    add_compile_options(-fsanitize=float-cast-overflow)
    # g++ 12 under -fsanitize=address reports std::function inside <regex> as maybe-uninitialized
    # (a known false positive of the instrumented code); the default build keeps the warning
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
if(TILTWING_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TILTWING_BUILD_FUZZ needs clang++ for libFuzzer: cmake --preset asan")
  endif()
  # coverage feedback for the fuzzers from all of tiltwing's code; the fuzz targets link -fsanitize=fuzzer
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# ---- dependencies (all from Debian 12; see scripts/install-deps.sh) ----
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

# NLopt ships two configs; nlopt_cxx is the complete one (AGS/StoGO compiled in).
find_package(NLopt 2.7 REQUIRED CONFIG PATHS /usr/lib/x86_64-linux-gnu/cmake/nlopt_cxx NO_DEFAULT_PATH)
if(TARGET NLopt::nlopt_cxx)
  set(TILTWING_NLOPT NLopt::nlopt_cxx)
else()
  set(TILTWING_NLOPT NLopt::nlopt)
endif()

# IPOPT has no CMake config; its .pc adds -DHAVE_CSTDDEF which IpSmartPtr.hpp needs.
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
add_library(tiltwing::glpk UNKNOWN IMPORTED)
set_target_properties(tiltwing::glpk PROPERTIES IMPORTED_LOCATION ${GLPK_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${GLPK_INCLUDE_DIR})

find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

find_package(mujoco 2.2 REQUIRED)
# mujoco::mujoco lists /usr/include/libqhull_r even when libqhull-dev is absent; drop it so generation never fails.
get_target_property(_mj_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER _mj_inc EXCLUDE REGEX "libqhull_r")
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mj_inc}")

pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
find_package(PNG REQUIRED)

# ---- project ----
add_subdirectory(common)
add_subdirectory(planner)
add_subdirectory(sim)
add_subdirectory(render)
add_subdirectory(eval)
add_subdirectory(app)
add_subdirectory(examples/c_controller)  # the example controller plugin (docs/simulator.md)
add_subdirectory(python)  # the optional Python package (docs/python.md)

if(TILTWING_BUILD_TESTS OR TILTWING_BUILD_BENCH)
  add_subdirectory(tests/support)  # shared by the solver comparisons of tests/planner and bench
endif()
if(TILTWING_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(TILTWING_BUILD_TESTS OR TILTWING_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)  # the fuzzers' regression tests, and the fuzzers themselves
endif()
if(TILTWING_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
