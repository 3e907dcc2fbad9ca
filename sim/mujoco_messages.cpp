#include "sim/mujoco_messages.h"

#include <mujoco/mujoco.h>

namespace tiltwing {

namespace {
MujocoMessageGuard* g_active = nullptr;  // innermost guard; the hooks carry no user pointer

void errorHook(const char* msg) {
  // MuJoCo must not continue after mju_error; unwinding through its C frames is fine on x86-64 ELF
  throw MujocoError(std::string("MuJoCo error: ") + msg);
}
}  // namespace

void mujocoWarningHook(const char* msg) {
  // every enclosing guard records it; the outermost foreign hook is then called once
  for (MujocoMessageGuard* g = g_active; g; g = g->prev_guard_) {
    if (g->warnings_++ == 0) g->first_ = msg;
    if (g->prev_warning_ != mujocoWarningHook) {
      if (g->prev_warning_) g->prev_warning_(msg);
      return;
    }
  }
}

MujocoMessageGuard::MujocoMessageGuard()
    : prev_error_(mju_user_error), prev_warning_(mju_user_warning), prev_guard_(g_active) {
  mju_user_error = errorHook;
  mju_user_warning = mujocoWarningHook;
  g_active = this;
}

MujocoMessageGuard::~MujocoMessageGuard() {
  mju_user_error = prev_error_;
  mju_user_warning = prev_warning_;
  g_active = prev_guard_;
}

int MujocoMessageGuard::warningCount() const { return warnings_; }
std::string MujocoMessageGuard::firstWarning() const { return first_; }
void MujocoMessageGuard::clear() {
  warnings_ = 0;
  first_.clear();
}

}  // namespace tiltwing
