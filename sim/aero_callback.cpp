#include "sim/aero_callback.h"

#include <algorithm>
#include <cmath>

namespace tiltwing {

namespace {

const AeroContext* g_ctx = nullptr;  // the hook carries no user pointer

void aeroPassive(const mjModel* m, mjData* d) {
  const AeroContext* ctx = g_ctx;
  if (!ctx) return;
  double wind[2];
  const AeroState s = evaluateAero(m, d, *ctx, wind);
  const mjtNum force[3] = {s.force[0], 0, s.force[1]};
  const mjtNum torque[3] = {0, 0, 0};
  mj_applyFT(m, d, force, torque, d->site_xpos + 3 * ctx->ids.site_aero, ctx->ids.body_wing, d->qfrc_passive);
}

}  // namespace

AeroState evaluateAero(const mjModel* m, const mjData* d, const AeroContext& ctx, double wind_out[2]) {
  const AircraftIndices& ix = ctx.ids;
  const mjtNum* p = d->site_xpos + 3 * ix.site_aero;
  mjtNum vel[6];  // [angular, linear] of the site, world frame
  mj_objectVelocity(m, d, mjOBJ_SITE, ix.site_aero, vel, 0);
  wind_out[0] = wind_out[1] = 0;
  if (ctx.wind) ctx.wind->velocity(d->time, p[0], p[2], wind_out);
  const double v_air[2] = {vel[3] - wind_out[0], vel[5] - wind_out[1]};
  // propeller axis = z axis of thrust_site (third column of its rotation matrix)
  const mjtNum* r = d->site_xmat + 9 * ix.site_thrust;
  const double axis[2] = {r[2], r[8]};
  double t = d->ctrl[ix.act_thrust];
  if (m->actuator_ctrllimited[ix.act_thrust]) {
    t = std::clamp(t, m->actuator_ctrlrange[2 * ix.act_thrust], m->actuator_ctrlrange[2 * ix.act_thrust + 1]);
  }
  return aeroForcesAxis(ctx.params, v_air, axis, t, ctx.blend_speed);
}

AeroCallbackGuard::AeroCallbackGuard(const AeroContext* ctx) : prev_cb_(mjcb_passive), prev_ctx_(g_ctx) {
  g_ctx = ctx;
  mjcb_passive = aeroPassive;
}

AeroCallbackGuard::~AeroCallbackGuard() {
  mjcb_passive = prev_cb_;
  g_ctx = prev_ctx_;
}

}  // namespace tiltwing
