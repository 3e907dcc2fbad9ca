#include "render/mj_error_scope.h"

#include "render/gl_context.h"

namespace tiltwing {

MjErrorScope::MjErrorScope(std::string what)
    : guard_([what = std::move(what)](const char* msg) { throw GlError("MuJoCo (" + what + "): " + msg); }) {}

}  // namespace tiltwing
