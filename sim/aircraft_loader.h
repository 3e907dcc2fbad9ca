// The one loader of the aircraft: an MJCF model into mjModel, and its parameters into AircraftParams.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include <mujoco/mujoco.h>

#include "planner/aircraft_params.h"

namespace tiltwing {

/// Thrown when a model file cannot be loaded or lacks a required body, joint or numeric.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct MjDataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using UniqueMjModel = std::unique_ptr<mjModel, MjModelDeleter>;
using UniqueMjData = std::unique_ptr<mjData, MjDataDeleter>;

/// Loads an MJCF file; throws ModelError naming the file and MuJoCo's reason.
UniqueMjModel loadModel(const std::string& path);

/// Reads the aircraft parameters from a loaded model; `source` names it in error messages.
AircraftParams readAircraftParams(const mjModel* m, const std::string& source);

/// Loads an MJCF file and reads its aircraft parameters.
AircraftParams loadAircraftParams(const std::string& path);

/// Index of a named element, or throws ModelError naming the file, the element kind and the name.
int requireId(const mjModel* m, mjtObj type, const char* name, const std::string& source);

}  // namespace tiltwing
