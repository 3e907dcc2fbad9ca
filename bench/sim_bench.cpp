// Simulator throughput in one run: the model stepped bare, with the aerodynamic callback, with wind,
// and the full simulate() (tvlqr at 100 Hz, gust + Dryden, 100 Hz log). Prints steps per second, the
// cost of aerodynamics and control relative to bare stepping, and the real-time factor.
//   sim_bench [seconds_per_case]   (default 3)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "planner/aerodynamics.h"
#include "sim/aero_callback.h"
#include "sim/aircraft_loader.h"
#include "sim/mujoco_messages.h"
#include "sim/simulator.h"

namespace tw = tiltwing;

namespace {

// level trim at speed v: T cos a = D, T sin a + L = m g (Newton on the planner's wake law)
void levelTrim(const tw::AircraftParams& p, double v, double* t, double* a) {
  for (int it = 0; it < 50; ++it) {
    auto res = [&](double tt, double aa, double r[2]) {
      const tw::WingForces w = tw::wingForces(p, v, aa, tt);
      r[0] = tt * std::cos(aa) - w.drag;
      r[1] = tt * std::sin(aa) + w.lift - p.mass * p.gravity;
    };
    double r[2], rt[2], ra[2];
    res(*t, *a, r);
    res(*t + 1e-3, *a, rt);
    res(*t, *a + 1e-7, ra);
    const double j00 = (rt[0] - r[0]) / 1e-3, j01 = (ra[0] - r[0]) / 1e-7;
    const double j10 = (rt[1] - r[1]) / 1e-3, j11 = (ra[1] - r[1]) / 1e-7;
    const double det = j00 * j11 - j01 * j10;
    *t -= (r[0] * j11 - r[1] * j01) / det;
    *a -= (j00 * r[1] - j10 * r[0]) / det;
  }
}

// steps per second of mj_step from the trim state, resetting every 10 simulated seconds
double stepRate(const mjModel* m, mjData* d, const tw::AircraftIndices& ix, double v, double thrust, double alpha,
                double seconds, tw::WindField* wind) {
  auto reset = [&] {
    mj_resetData(m, d);
    d->qpos[ix.qpos_tilt] = alpha;
    d->qvel[ix.dof_x] = v;
    d->ctrl[ix.act_thrust] = thrust;
  };
  reset();
  const long reset_every = std::lround(10 / m->opt.timestep);
  long steps = 0;
  const auto start = std::chrono::steady_clock::now();
  double elapsed = 0;
  while (elapsed < seconds) {
    for (long i = 0; i < 1000; ++i, ++steps) {
      if (steps % reset_every == 0) reset();
      if (wind) wind->update(d->time + m->opt.timestep, v, d->qpos[ix.qpos_z]);
      mj_step(m, d);
    }
    elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return steps / elapsed;
}

}  // namespace

int main(int argc, char** argv) {
  const double seconds = argc > 1 ? std::atof(argv[1]) : 3.0;
  const std::string path = std::string(TILTWING_SOURCE_DIR) + "/models/vahana.xml";
  tw::MujocoMessageGuard messages;
  const tw::UniqueMjModel m = tw::loadModel(path);
  const tw::AircraftParams p = tw::readAircraftParams(m.get(), path);
  const tw::AircraftIndices ix = tw::findAircraftIndices(m.get(), path);
  tw::UniqueMjData d(mj_makeData(m.get()));
  const double v = 20;
  double thrust = 1000, alpha = 0.2;
  levelTrim(p, v, &thrust, &alpha);

  tw::WindSettings ws;
  ws.gust.enabled = true;
  ws.gust.start_m = 50;
  ws.dryden.enabled = true;
  ws.dryden.w20_mps = 15.4;

  // a 20 s level-trim plan for the full simulate(): tvlqr, gust + Dryden, log at 100 Hz
  tw::Plan plan;
  const int rows = 200;
  plan.resize(rows + 1);
  for (int k = 0; k <= rows; ++k) {
    plan.t[k] = 0.1 * k;
    plan.s[k] = plan.x[k] = v * plan.t[k];
    plan.v[k] = v;
    plan.iw[k] = plan.alpha[k] = alpha;
    plan.thrust[k] = thrust;
    plan.gamma_lo[k] = -0.01;
    plan.gamma_hi[k] = 0.01;
  }
  tw::SimSettings s;
  s.initial_tilt_rate = 0;

  // the machine may be shared: interleave short rounds of every case and keep each case's best
  const int rounds = 15;
  double bare = 0, aero = 0, windy = 0, full = 0, rtf = 0, design = 0;
  long steps = 0;
  for (int rep = 0; rep < rounds; ++rep) {
    bare = std::max(bare, stepRate(m.get(), d.get(), ix, v, thrust, alpha, seconds / rounds, nullptr));
    tw::AeroContext ctx;
    ctx.params = p;
    ctx.ids = ix;
    {
      tw::AeroCallbackGuard guard(&ctx);
      aero = std::max(aero, stepRate(m.get(), d.get(), ix, v, thrust, alpha, seconds / rounds, nullptr));
    }
    tw::WindField wind(ws);
    wind.reset(0, v, 0);
    ctx.wind = &wind;
    {
      tw::AeroCallbackGuard guard(&ctx);
      windy = std::max(windy, stepRate(m.get(), d.get(), ix, v, thrust, alpha, seconds / rounds, &wind));
    }
    const tw::SimResult r = tw::simulate(m.get(), p, plan, s, ws, tw::ControllerSettings{});
    if (r.status != tw::SimStatus::Ok) {
      std::fprintf(stderr, "sim_bench: simulation failed: %s\n", r.message.c_str());
      return 1;
    }
    if (r.metrics.steps_per_s > full) {
      full = r.metrics.steps_per_s;
      rtf = r.metrics.real_time_factor;
      design = r.metrics.design_s;
      steps = r.metrics.steps;
    }
  }
  if (messages.warningCount() > 0) {
    std::fprintf(stderr, "sim_bench: MuJoCo warning: %s\n", messages.firstWarning().c_str());
    return 1;
  }

  const double dt = m->opt.timestep;
  std::printf("tiltwing sim bench: models/vahana.xml, RK4, dt = %g s, level flight at %g m/s (best of %d interleaved rounds)\n", dt, v,
              rounds);
  std::printf("  %-52s %10.0f steps/s  %7.0fx real time\n", "bare mj_step (no callback)", bare, bare * dt);
  std::printf("  %-52s %10.0f steps/s  %7.0fx real time  cost %+5.1f%%\n", "+ aerodynamics (mjcb_passive, mj_applyFT)",
              aero, aero * dt, 100 * (bare / aero - 1));
  std::printf("  %-52s %10.0f steps/s  %7.0fx real time  cost %+5.1f%%\n", "+ wind (1-cosine gust + Dryden)", windy,
              windy * dt, 100 * (bare / windy - 1));
  std::printf("  %-52s %10.0f steps/s  %7.0fx real time  cost %+5.1f%%\n",
              "full simulate(): tvlqr 100 Hz, wind, 100 Hz log", full, rtf, 100 * (bare / full - 1));
  std::printf("  (full run: %ld steps for 20 s simulated; tvlqr design %.3f s, not in the rate)\n", steps, design);
  std::printf("  aerodynamics + control cost %.1f%% of bare stepping (target <= 25%%); real-time factor %.0f\n",
              100 * (bare / full - 1), rtf);
  return 0;
}
