// Turns MuJoCo's fatal errors into exceptions for the span of a scope.
#pragma once

#include <string>

namespace tiltwing {

/// While alive, a MuJoCo error (mju_error) throws GlError("MuJoCo: ...") instead of ending the
/// process. mju_user_error is process-wide, so the previous handler is restored on exit.
class MjErrorScope {
 public:
  /// Installs the throwing handler; `what` prefixes messages (e.g. "mjr_makeContext").
  explicit MjErrorScope(std::string what);
  ~MjErrorScope();
  MjErrorScope(const MjErrorScope&) = delete;
  MjErrorScope& operator=(const MjErrorScope&) = delete;

 private:
  void (*previous_)(const char*);
};

}  // namespace tiltwing
