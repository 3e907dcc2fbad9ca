// MuJoCo's process-wide error and warning hooks, installed by one RAII guard (MuJoCo 2.2.2 has no
// per-model hooks): errors become exceptions instead of "Press Enter to exit", warnings are recorded
// so a simulation can report them as a status.
#pragma once

#include <stdexcept>
#include <string>

namespace tiltwing {

/// A fatal MuJoCo error (mju_error), thrown from the error hook.
class MujocoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Installs mju_user_error / mju_user_warning for its lifetime and restores the previous hooks.
/// Warnings are counted and the first one kept; the previous warning hook (e.g. a test's) is still
/// called, so nesting never hides a warning. Not thread-safe: MuJoCo's hooks are globals.
class MujocoMessageGuard {
 public:
  MujocoMessageGuard();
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
  void (*prev_error_)(const char*);
  void (*prev_warning_)(const char*);
  MujocoMessageGuard* prev_guard_;
  int warnings_ = 0;
  std::string first_;
  friend void mujocoWarningHook(const char* msg);
};

}  // namespace tiltwing
