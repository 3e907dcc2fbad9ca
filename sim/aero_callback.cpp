#include "sim/aero_callback.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>

namespace tiltwing {

namespace {

// the hook carries no user pointer: each thread's simulation finds its own context here, so
// simulations on several threads (tiltwing batch) never see each other's aircraft or wind
thread_local const AeroContext* t_ctx = nullptr;

// mjcb_passive is one process-wide pointer: installed by the first live guard (any thread) and
// restored by the last one, under this mutex
std::mutex g_install_mutex;
int g_live_guards = 0;
std::atomic<mjfGeneric> g_saved_cb{nullptr};  // the callback before the first guard

void aeroPassive(const mjModel* m, mjData* d) {
  const AeroContext* ctx = t_ctx;
  if (!ctx) {
    // a thread without a guard keeps whatever callback it had before any guard existed
    if (mjfGeneric prev = g_saved_cb.load(std::memory_order_relaxed)) prev(m, d);
    return;
  }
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

AeroCallbackGuard::AeroCallbackGuard(const AeroContext* ctx) : prev_ctx_(t_ctx) {
  std::lock_guard<std::mutex> lock(g_install_mutex);
  if (g_live_guards++ == 0) {
    g_saved_cb.store(mjcb_passive);
    mjcb_passive = aeroPassive;
  }
  t_ctx = ctx;
}

AeroCallbackGuard::~AeroCallbackGuard() {
  std::lock_guard<std::mutex> lock(g_install_mutex);
  t_ctx = prev_ctx_;
  if (--g_live_guards == 0) mjcb_passive = g_saved_cb.load();
}

}  // namespace tiltwing
