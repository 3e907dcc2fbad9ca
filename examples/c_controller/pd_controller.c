/* An example tiltwing controller plugin in plain C: the plan's thrust and torque fed forward, with PD
 * corrections on the altitude error (thrust) and the tiltwing-angle error (torque).
 *
 *   T = T_ref + kp_alt (alt_ref - alt) + kd_alt (vz_ref - vz)
 *   M = M_ref + kp_iw (iw_ref - iw) + kd_iw (iw_rate_ref - iw_rate)
 *
 * Gains come from the scenario's `controller.settings` (defaults below); any other key is refused, so
 * that a misspelt gain is an error rather than a silent default. Built by CMake as a MODULE library. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "tiltwing/controller.h"

struct tiltwing_controller {
  double kp_alt; /* [N/m] */
  double kd_alt; /* [N/(m/s)] */
  double kp_iw;  /* [N m/rad] */
  double kd_iw;  /* [N m/(rad/s)] */
};

int tiltwing_controller_abi_version(void) { return TILTWING_CONTROLLER_ABI_VERSION; }

tiltwing_controller* tiltwing_controller_create(const tiltwing_controller_init* init, char* err, size_t errlen) {
  tiltwing_controller* c;
  size_t i;
  if (init->abi_version != TILTWING_CONTROLLER_ABI_VERSION) {
    snprintf(err, errlen, "built for ABI %d, called with %d", TILTWING_CONTROLLER_ABI_VERSION, init->abi_version);
    return NULL;
  }
  c = (tiltwing_controller*)malloc(sizeof *c);
  if (!c) {
    snprintf(err, errlen, "out of memory");
    return NULL;
  }
  /* defaults: about 0.6 rad/s, damping 0.6 on the 752 kg aircraft's altitude; the wing (1100 kg m^2)
   * answers a 1 degree error with 8.7 N m of the 50 N m torque range */
  c->kp_alt = 300;
  c->kd_alt = 600;
  c->kp_iw = 500;
  c->kd_iw = 300;
  for (i = 0; i < init->setting_count; ++i) {
    const tiltwing_setting* s = &init->settings[i];
    double* gain = strcmp(s->key, "kp_alt") == 0  ? &c->kp_alt
                   : strcmp(s->key, "kd_alt") == 0 ? &c->kd_alt
                   : strcmp(s->key, "kp_iw") == 0  ? &c->kp_iw
                   : strcmp(s->key, "kd_iw") == 0  ? &c->kd_iw
                                                   : NULL;
    if (!gain) {
      snprintf(err, errlen, "unknown setting '%s' (expected kp_alt, kd_alt, kp_iw, kd_iw)", s->key);
      free(c);
      return NULL;
    }
    if (!s->is_number) {
      snprintf(err, errlen, "setting '%s' must be a number, got '%s'", s->key, s->text);
      free(c);
      return NULL;
    }
    *gain = s->number;
  }
  return c;
}

int tiltwing_controller_step(tiltwing_controller* c, const tiltwing_controller_input* in,
                             tiltwing_controller_output* out) {
  const tiltwing_reference* r = &in->ref;
  out->T = r->T + c->kp_alt * (r->alt - in->alt) + c->kd_alt * (r->vz - in->vz);
  out->M = r->M + c->kp_iw * (r->iw - in->iw) + c->kd_iw * (r->iw_rate - in->iw_rate);
  return TILTWING_CONTROLLER_OK;
}

void tiltwing_controller_destroy(tiltwing_controller* c) { free(c); }
