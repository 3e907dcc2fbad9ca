// An OSMesa whose contexts cannot be created, preloaded (LD_PRELOAD) by tests/app/cli_run_test.cpp
// to reach the GL-failure path of `tiltwing run` on a machine where Mesa works.
extern "C" {

// same ABI as Mesa's: OSMesaContext is a pointer, GLenum unsigned, GLint int
void* OSMesaCreateContextExt(unsigned /*format*/, int /*depth*/, int /*stencil*/, int /*accum*/, void* /*share*/) {
  return nullptr;
}

void* OSMesaCreateContextAttribs(const int* /*attribs*/, void* /*share*/) { return nullptr; }

}  // extern "C"
