#include "sim/mujoco_messages.h"

#include <atomic>
#include <cstdio>
#include <mutex>

#include <mujoco/mujoco.h>

namespace tiltwing {

namespace {

using Hook = void (*)(const char*);

// innermost guard of this thread; the hooks carry no user pointer, and a warning raised by one
// thread's simulation belongs to that thread's guards only
thread_local MujocoMessageGuard* t_active = nullptr;

// the hooks are process-wide: installed by the first live guard (any thread), restored by the last
std::mutex g_install_mutex;
int g_live_guards = 0;
std::atomic<Hook> g_saved_error{nullptr}, g_saved_warning{nullptr};  // the hooks before the first guard

}  // namespace

void mujocoErrorHook(const char* msg) {
  // MuJoCo must not continue after mju_error; unwinding through its C frames is fine on x86-64 ELF
  if (!t_active) {
    if (Hook prev = g_saved_error.load(std::memory_order_relaxed)) prev(msg);
  }
  for (MujocoMessageGuard* g = t_active; g; g = g->prev_guard_) {
    if (g->thrower_) g->thrower_(msg ? msg : "unknown error");
  }
  throw MujocoError(std::string("MuJoCo error: ") + msg);
}

void mujocoWarningHook(const char* msg) {
  // every guard of this thread records it; the foreign hook from before the guards is then called once
  bool recorded = false;
  for (MujocoMessageGuard* g = t_active; g; g = g->prev_guard_) {
    if (!g->records_warnings_) continue;
    recorded = true;
    if (g->warnings_++ == 0) g->first_ = msg;
  }
  if (Hook prev = g_saved_warning.load(std::memory_order_relaxed)) {
    prev(msg);
  } else if (!recorded) {
    std::fprintf(stderr, "MuJoCo warning: %s\n", msg);  // what MuJoCo would have printed
  }
}

MujocoMessageGuard::MujocoMessageGuard() : prev_guard_(t_active) { install(); }

MujocoMessageGuard::MujocoMessageGuard(ErrorThrower thrower)
    : prev_guard_(t_active), thrower_(std::move(thrower)), records_warnings_(false) {
  install();
}

void MujocoMessageGuard::install() {
  std::lock_guard<std::mutex> lock(g_install_mutex);
  if (g_live_guards++ == 0) {
    g_saved_error.store(mju_user_error);
    g_saved_warning.store(mju_user_warning);
    mju_user_error = mujocoErrorHook;
    mju_user_warning = mujocoWarningHook;
  }
  t_active = this;
}

MujocoMessageGuard::~MujocoMessageGuard() {
  std::lock_guard<std::mutex> lock(g_install_mutex);
  t_active = prev_guard_;
  if (--g_live_guards == 0) {
    mju_user_error = g_saved_error.load();
    mju_user_warning = g_saved_warning.load();
  }
}

int MujocoMessageGuard::warningCount() const { return warnings_; }
std::string MujocoMessageGuard::firstWarning() const { return first_; }
void MujocoMessageGuard::clear() {
  warnings_ = 0;
  first_.clear();
}

}  // namespace tiltwing
