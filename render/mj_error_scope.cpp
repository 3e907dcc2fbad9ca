#include "render/mj_error_scope.h"

#include <mujoco/mujoco.h>

#include "render/gl_context.h"

namespace tiltwing {

namespace {

thread_local std::string g_what;  // what the innermost scope on this thread is doing

void throwingHandler(const char* msg) {
  // MuJoCo's C code has unwind tables on Debian (x86_64 ABI), so throwing through it is safe
  throw GlError("MuJoCo (" + g_what + "): " + (msg ? msg : "unknown error"));
}

}  // namespace

MjErrorScope::MjErrorScope(std::string what) : previous_(mju_user_error) {
  g_what = std::move(what);
  mju_user_error = throwingHandler;
}

MjErrorScope::~MjErrorScope() { mju_user_error = previous_; }

}  // namespace tiltwing
