// A scenario file: aircraft, path, boundary conditions and the settings of every stage.
#pragma once

#include <string>

#include "eval/batch_settings.h"
#include "eval/checks.h"
#include "eval/render_settings.h"
#include "eval/yaml_reader.h"
#include "planner/path.h"
#include "planner/planner.h"
#include "sim/simulator.h"
#include "sim/tracking_controller.h"
#include "sim/wind.h"

namespace tiltwing {

/// Output settings (scenario section `output`).
struct OutputSettings {
  std::string dir;  // default output folder when --out is not given (relative to the working directory)
};

/// A fully validated scenario.
struct Scenario {
  std::string file;            // the YAML file as given
  std::string name;            // `name`, or the file's stem
  std::string description;
  std::string aircraft;        // resolved path of the MJCF model
  PathSpec path;
  BoundaryConditions boundary;
  PlannerSettings planner;
  OutputSettings output;
  SimSettings sim;                 // section `sim` (eval/scenario_sim.cpp)
  ControllerSettings controller;   // section `controller`
  WindSettings wind;               // section `wind`
  RenderSettings render;           // section `render` (eval/scenario_render.cpp)
  std::vector<Check> checks;       // section `checks` (eval/scenario_render.cpp, eval/checks.h)
  BatchSettings batch;             // section `batch` (eval/scenario_batch.cpp)
  TuneSettings tune;               // section `tune` (eval/scenario_batch.cpp)
  std::vector<std::string> includes;  // files merged by `include` (sections only; yaml_reader.h)
};

/// Reads the simulator's sections `sim`, `controller` and `wind` into `sc` (eval/scenario_sim.cpp).
void parseSimSections(YamlMap& root, Scenario* sc);

/// Reads the sections only `tiltwing run` uses, `render` and `checks`, into `sc` (eval/scenario_render.cpp);
/// call after the planner's and simulator's sections, which the checks' metrics depend on.
void parseRunSections(YamlMap& root, Scenario* sc);

/// Reads the sections of `tiltwing batch` and `tiltwing tune`, `batch` and `tune`, into `sc`
/// (eval/scenario_batch.cpp); call after the simulator's sections, whose wind the batch varies.
void parseBatchSections(YamlMap& root, Scenario* sc);

/// Reads and validates a scenario file; throws ScenarioError naming the file, line and key.
Scenario loadScenario(const std::string& file);

/// Parses a scenario from YAML text; `file` labels errors and anchors relative paths.
Scenario parseScenario(const std::string& text, const std::string& file);

}  // namespace tiltwing
