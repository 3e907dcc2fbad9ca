// MuJoCo's process-wide error and warning hooks, installed by one RAII guard (MuJoCo 2.2.2 has no
// per-model hooks): errors become exceptions instead of "Press Enter to exit", warnings are recorded
// so a simulation can report them as a status.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>

namespace tiltwing {

/// A fatal MuJoCo error (mju_error), thrown from the error hook.
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Routes MuJoCo's errors and warnings on this thread to this guard for its lifetime. Warnings are
/// counted and the first one kept by every guard of the thread; the hook from before the first
/// guard (e.g. a test's) is still called, so nesting never hides a warning. MuJoCo's hooks are
/// globals: the first live guard of the process installs them, the last restores the previous ones.
/// Thread-safe; guards on one thread must be destroyed in reverse order of creation.
class MujocoMessageGuard {
 public:
  /// Called with the message of a MuJoCo error on this thread; must throw (e.g. a module's own error type).
  using ErrorThrower = std::function<void(const char* msg)>;

  MujocoMessageGuard();
  /// A guard whose errors `thrower` turns into exceptions, and which leaves warnings to the enclosing
  /// guard (or to MuJoCo's printing): what a scope that only needs errors as exceptions wants.
  explicit MujocoMessageGuard(ErrorThrower thrower);
  ~MujocoMessageGuard();
  MujocoMessageGuard(const MujocoMessageGuard&) = delete;
  MujocoMessageGuard& operator=(const MujocoMessageGuard&) = delete;

  /// Number of warnings since construction or the last clear().
  int warningCount() const;
  /// Text of the first warning since construction or the last clear().
  std::string firstWarning() const;
  /// Forgets recorded warnings.
  void clear();

 private:
  void install();
  MujocoMessageGuard* prev_guard_;  // the thread's enclosing guard
  ErrorThrower thrower_;            // empty: throw MujocoError
  bool records_warnings_ = true;
  int warnings_ = 0;
  std::string first_;
  friend void mujocoWarningHook(const char* msg);
  friend void mujocoErrorHook(const char* msg);
};

}  // namespace tiltwing
