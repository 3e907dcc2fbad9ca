/* Test plugins that fail on purpose, one per compile definition:
 *   WRONG_ABI   reports an ABI version tiltwing does not have
 *   NAN_OUTPUT  commands a NaN thrust from its third tick on
 *   FAIL_CREATE refuses to be created, with a reason */
#include <math.h>
#include <stdlib.h>
#include <stdio.h>

#include "tiltwing/controller.h"

struct tiltwing_controller {
  long ticks;
};

int tiltwing_controller_abi_version(void) {
#ifdef WRONG_ABI
  return TILTWING_CONTROLLER_ABI_VERSION + 1000;
#else
  return TILTWING_CONTROLLER_ABI_VERSION;
#endif
}

tiltwing_controller* tiltwing_controller_create(const tiltwing_controller_init* init, char* err, size_t errlen) {
  tiltwing_controller* c;
  (void)init;
#ifdef FAIL_CREATE
  snprintf(err, errlen, "refusing on purpose");
  return NULL;
#endif
  c = (tiltwing_controller*)calloc(1, sizeof *c);
  if (!c) snprintf(err, errlen, "out of memory");
  return c;
}

int tiltwing_controller_step(tiltwing_controller* c, const tiltwing_controller_input* in,
                             tiltwing_controller_output* out) {
  out->T = in->ref.T;
  out->M = in->ref.M;
#ifdef NAN_OUTPUT
  if (c->ticks >= 2) out->T = NAN;
#endif
  ++c->ticks;
  return TILTWING_CONTROLLER_OK;
}

void tiltwing_controller_destroy(tiltwing_controller* c) { free(c); }
