// Turns MuJoCo's fatal errors into GlError for the span of a scope.
#pragma once

#include <string>

#include "sim/mujoco_messages.h"

namespace tiltwing {

/// While alive, a MuJoCo error (mju_error) on this thread throws GlError("MuJoCo (what): ...")
/// instead of ending the process. MuJoCo's hooks are owned by sim's MujocoMessageGuard; this scope is
/// one such guard, so it nests with the simulator's guards in any order of lifetimes.
class MjErrorScope {
 public:
  /// Installs the throwing handler; `what` prefixes messages (e.g. "mjr_makeContext").
  explicit MjErrorScope(std::string what);

 private:
  MujocoMessageGuard guard_;
};

}  // namespace tiltwing
