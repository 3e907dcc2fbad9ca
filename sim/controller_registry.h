// The controllers a scenario can name, as one explicit list (no static self-registration). Adding a
// controller: one file defining its make function, and one line in controllerRegistry().
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sim/tracking_controller.h"

namespace tiltwing {

/// Makes a controller for a plan; design() is called afterwards.
using ControllerFactory = std::unique_ptr<Controller> (*)(const ControllerContext& c);

/// One registered controller.
struct ControllerEntry {
  const char* name;  // the scenario's controller.type
  ControllerFactory make;
};

/// A list of controllers to choose from by name.
using ControllerRegistry = std::vector<ControllerEntry>;

/// The built-in controllers, in the order the help texts list them.
const ControllerRegistry& controllerRegistry();

/// The registry's names, comma-separated ("open_loop, tvlqr, ...").
std::string controllerNames(const ControllerRegistry& registry = controllerRegistry());

/// Makes the controller named by c.settings.type from `registry`; nullptr if none has that name.
std::unique_ptr<Controller> makeController(const ControllerContext& c,
                                           const ControllerRegistry& registry = controllerRegistry());

// the built-in controllers' make functions, each defined in its own file
std::unique_ptr<Controller> makeOpenLoopController(const ControllerContext& c);  // open_loop_controller.cpp
std::unique_ptr<Controller> makeTvlqrController(const ControllerContext& c);     // tvlqr_controller.cpp
std::unique_ptr<Controller> makePluginController(const ControllerContext& c);    // plugin_controller.cpp
std::unique_ptr<Controller> makeMpcController(const ControllerContext& c);       // mpc_controller.cpp

}  // namespace tiltwing
