# The Python package `tiltwing` (docs/python.md): a pybind11 extension over the eval/ and sim/ layers,
# with a small pure-Python wrapper, laid out in build/python so that PYTHONPATH=build/python imports it.
# Optional: built by default when Debian's pybind11-dev and NumPy are found, skipped otherwise.
option(TILTWING_BUILD_PYTHON "Build the Python package (needs pybind11-dev, python3-dev, python3-numpy)" ON)

if(NOT TILTWING_BUILD_PYTHON)
  message(STATUS "tiltwing Python package: off (TILTWING_BUILD_PYTHON=OFF)")
  return()
endif()
# an instrumented extension cannot be loaded by the uninstrumented /usr/bin/python3
if(TILTWING_SANITIZE OR TILTWING_BUILD_FUZZ)
  message(STATUS "tiltwing Python package: skipped in sanitizer and fuzzer builds")
  return()
endif()

# Debian's interpreter, never a python3 that comes first on PATH: the extension is built for its ABI
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter the package is built for")
find_package(Python3 COMPONENTS Interpreter Development.Module NumPy)
if(NOT Python3_FOUND)
  message(STATUS "tiltwing Python package: skipped (needs python3-dev and python3-numpy for ${Python3_EXECUTABLE}; "
                 "scripts/install-deps.sh installs them)")
  return()
endif()
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "tiltwing Python package: skipped (pybind11 not found: apt-get install pybind11-dev)")
  return()
endif()
message(STATUS "tiltwing Python package: building for ${Python3_EXECUTABLE} ${Python3_VERSION} "
               "(pybind11 ${pybind11_VERSION}, NumPy ${Python3_NumPy_VERSION}) into ${CMAKE_BINARY_DIR}/python")

# the static libraries end up inside a shared object
foreach(lib tiltwing_common tiltwing_planner tiltwing_sim tiltwing_render tiltwing_eval)
  set_property(TARGET ${lib} PROPERTY POSITION_INDEPENDENT_CODE ON)
endforeach()

pybind11_add_module(tiltwing_python MODULE NO_EXTRAS  # no LTO: the link stays quick on a busy machine
  module.cpp
  arrays.cpp
  errors.cpp
  interruptible.cpp
  json_to_python.cpp
  observation.cpp
  scenario_binding.cpp
  plan_binding.cpp
  python_controller.cpp
  render_binding.cpp
  batch_binding.cpp
  sim_binding.cpp
  stepped_simulation.cpp
  stepped_simulator_binding.cpp
)
target_link_libraries(tiltwing_python PRIVATE tiltwing_eval tiltwing_sim tiltwing_planner tiltwing_common)
set(TILTWING_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
set_target_properties(tiltwing_python PROPERTIES
  OUTPUT_NAME _tiltwing
  LIBRARY_OUTPUT_DIRECTORY ${TILTWING_PYTHON_DIR}/tiltwing)

# the pure-Python part of the package beside the extension (configure_file: copied again when edited)
foreach(py __init__.py cluster.py)
  configure_file(tiltwing/${py} ${TILTWING_PYTHON_DIR}/tiltwing/${py} COPYONLY)
endforeach()

# for tests/python: the package is there to import
set(TILTWING_PYTHON_DIR ${TILTWING_PYTHON_DIR} PARENT_SCOPE)
set(TILTWING_PYTHON_READY ON PARENT_SCOPE)
