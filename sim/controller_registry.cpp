#include "sim/controller_registry.h"

namespace tiltwing {

const ControllerRegistry& controllerRegistry() {
  static const ControllerRegistry registry = {
      {"open_loop", &makeOpenLoopController},
      {"tvlqr", &makeTvlqrController},
      {"plugin", &makePluginController},
      {"mpc", &makeMpcController},
  };
  return registry;
}

std::string controllerNames(const ControllerRegistry& registry) {
  std::string names;
  for (const ControllerEntry& e : registry) names += (names.empty() ? "" : ", ") + std::string(e.name);
  return names;
}

std::unique_ptr<Controller> makeController(const ControllerContext& c, const ControllerRegistry& registry) {
  for (const ControllerEntry& e : registry) {
    if (c.settings.type.name == e.name) return e.make(c);
  }
  return nullptr;
}

const char* toString(const ControllerType& t) { return t.name.c_str(); }

bool parseControllerType(const std::string& name, ControllerType* out) {
  for (const ControllerEntry& e : controllerRegistry()) {
    if (name == e.name) {
      out->name = name;
      return true;
    }
  }
  return false;
}

}  // namespace tiltwing
