// A test fixture that loads the aircraft model once per suite and flies plans on it: the base of the
// closed-loop simulator and controller tests.
#pragma once

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "sim/aircraft_loader.h"
#include "sim/simulator.h"

namespace tiltwing {

class AircraftModelTest : public ::testing::Test {
 protected:
  static std::string modelPath() { return std::string(TILTWING_SOURCE_DIR) + "/models/vahana.xml"; }
  static void SetUpTestSuite() {
    model_ = loadModel(modelPath()).release();
    params_ = readAircraftParams(model_, modelPath());
  }
  static void TearDownTestSuite() {
    mj_deleteModel(model_);
    model_ = nullptr;
  }
  /// Flies `plan` under `c`; the tilt starts at rest (Omega_0 = 0), like the scenarios, unless `s` sets it.
  static SimResult fly(const Plan& plan, const ControllerSettings& c, const WindSettings& wind = {}, SimSettings s = {}) {
    if (std::isnan(s.initial_tilt_rate)) s.initial_tilt_rate = 0;
    return simulate(model_, params_, plan, s, wind, c);
  }
  static inline mjModel* model_ = nullptr;
  static inline AircraftParams params_;
};

}  // namespace tiltwing
