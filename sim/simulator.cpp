#include "sim/simulator.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "sim/aero_callback.h"
#include "sim/aircraft_indices.h"
#include "sim/aircraft_loader.h"
#include "sim/mujoco_messages.h"
#include "sim/plan_consistency.h"
#include "sim/plan_reference.h"

namespace tiltwing {

const char* toString(SimStatus s) {
  switch (s) {
    case SimStatus::Ok: return "ok";
    case SimStatus::Diverged: return "diverged";
    case SimStatus::MujocoWarning: return "mujoco_warning";
    case SimStatus::MujocoError: return "mujoco_error";
    case SimStatus::DesignFailed: return "design_failed";
  }
  return "unknown";
}

namespace {

// number of physics steps in `period`; throws if the period is not a whole multiple of dt
long stepsPer(double period, double dt, const char* what) {
  const long n = std::lround(period / dt);
  if (n < 1 || std::abs(n * dt - period) > 1e-9 * std::max(1.0, period)) {
    char buf[200];
    std::snprintf(buf, sizeof(buf), "%s period %g s is not a whole multiple of the physics step %g s", what, period, dt);
    throw SimInputError(buf);
  }
  return n;
}

std::string at(double t) {
  char buf[48];
  std::snprintf(buf, sizeof(buf), "t = %.3f s", t);
  return buf;
}

}  // namespace

SimResult simulate(const mjModel* model, const AircraftParams& params, const Plan& plan, const SimSettings& s,
                   const WindSettings& ws, const ControllerSettings& cs) {
  if (plan.size() < 2) throw SimInputError("the plan needs at least 2 points");
  if (!(s.log_hz > 0) || !(cs.rate_hz > 0)) throw SimInputError("log and control rates must be positive");
  if (ws.dryden.enabled && !(ws.dryden.sample_hz > 0)) throw SimInputError("the turbulence sample rate must be positive");

  SimResult res;
  MujocoMessageGuard messages;
  UniqueMjModel m(mj_copyModel(nullptr, model));
  if (s.timestep_s > 0) m->opt.timestep = s.timestep_s;
  const double dt = m->opt.timestep;
  const long steps_per_tick = stepsPer(1.0 / cs.rate_hz, dt, "control");
  const long steps_per_log = stepsPer(1.0 / s.log_hz, dt, "log");
  const AircraftIndices ix = findAircraftIndices(m.get(), "model");

  WindField wind(ws);
  AeroContext ctx;
  ctx.params = params;
  ctx.ids = ix;
  ctx.blend_speed = s.blend_speed_mps;
  AeroCallbackGuard callback(&ctx);

  const PlanReference ref(plan);
  const double t0 = ref.startTime();
  const double t_end = ref.endTime() + s.extra_time_s;
  // run to the first log tick at or after the end, so sim.csv keeps its fixed rate to the last row
  const long log_ticks = static_cast<long>(std::ceil((t_end - t0) / (steps_per_log * dt) - 1e-9));
  const long n_steps = log_ticks * steps_per_log;

  // the controller is designed in still air
  TrackingController controller(cs, ref, ix, m.get());
  res.metrics.controller = toString(cs.type);
  const auto design_start = std::chrono::steady_clock::now();
  try {
    if (!controller.design(m.get(), t0 + n_steps * dt, &res.message)) {
      res.status = SimStatus::DesignFailed;
      return res;
    }
  } catch (const MujocoError& e) {
    res.status = SimStatus::MujocoError;
    res.message = std::string("while designing the controller: ") + e.what();
    return res;
  }
  res.metrics.design_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - design_start).count();
  if (messages.warningCount() > 0) {
    res.status = SimStatus::MujocoWarning;
    res.message = "MuJoCo warning while designing the controller: " + messages.firstWarning();
    return res;
  }
  ctx.wind = &wind;

  // initial state from the plan's first row: air-relative velocity V0 along gamma0, theta = 0
  UniqueMjData d(mj_makeData(m.get()));
  const ReferenceSample r0 = ref.at(t0);
  wind.reset(t0, r0.v, r0.alt);
  double w0[2];
  wind.velocity(t0, r0.x, r0.alt, w0);
  d->time = t0;
  d->qpos[ix.qpos_x] = r0.x;
  d->qpos[ix.qpos_z] = r0.alt;
  d->qpos[ix.qpos_pitch] = 0;
  d->qpos[ix.qpos_tilt] = r0.iw;
  d->qvel[ix.dof_x] = r0.vx + w0[0];
  d->qvel[ix.dof_z] = r0.vz + w0[1];
  d->qvel[ix.dof_pitch] = 0;
  d->qvel[ix.dof_tilt] = std::isnan(s.initial_tilt_rate) ? r0.iw_rate : s.initial_tilt_rate;

  SimLog& log = res.log;
  log.reserve(static_cast<size_t>(n_steps / steps_per_log) + 2);
  ControlCommand cmd;
  long ticks = 0, sat_t = 0, sat_m = 0, sat_any = 0, steps = 0;

  const auto start = std::chrono::steady_clock::now();
  try {
    for (long i = 0; i <= n_steps; ++i) {
      const double t = t0 + i * dt;
      if (i % steps_per_tick == 0) {
        cmd = controller.compute(t, d.get());
        d->ctrl[ix.act_thrust] = cmd.thrust;
        d->ctrl[ix.act_tilt] = cmd.torque;
        d->ctrl[ix.act_pitch] = cmd.torque;  // pitch-hold feedforward cancels the hinge reaction
        ++ticks;
        sat_t += cmd.thrust_saturated;
        sat_m += cmd.torque_saturated;
        sat_any += cmd.thrust_saturated || cmd.torque_saturated;
      }
      if (i % steps_per_log == 0) {
        // positions and velocities at t (mj_step leaves those of its last RK4 stage); no dynamics needed
        mj_kinematics(m.get(), d.get());
        mj_comPos(m.get(), d.get());
        mj_comVel(m.get(), d.get());
        double w[2];
        const AeroState a = evaluateAero(m.get(), d.get(), ctx, w);
        const ReferenceSample r = ref.at(t);
        log.t.push_back(t);
        log.x.push_back(d->qpos[ix.qpos_x]);
        log.alt.push_back(d->qpos[ix.qpos_z]);
        log.v.push_back(a.v);
        log.gamma.push_back(a.gamma);
        log.theta.push_back(d->qpos[ix.qpos_pitch]);
        log.iw.push_back(d->qpos[ix.qpos_tilt]);
        log.alpha.push_back(a.alpha);
        log.alpha_e.push_back(a.alpha_e);
        log.thrust.push_back(cmd.thrust);
        log.torque.push_back(cmd.torque);
        log.thrust_ff.push_back(cmd.thrust_ff);
        log.torque_ff.push_back(cmd.torque_ff);
        log.wind_x.push_back(w[0]);
        log.wind_z.push_back(w[1]);
        log.x_ref.push_back(r.x);
        log.alt_ref.push_back(r.alt);
        log.v_ref.push_back(r.v);
        log.iw_ref.push_back(r.iw);
      }
      if (i == n_steps) break;

      // turbulence samples for the coming step, from the current air-relative state
      if (ws.dryden.enabled) {
        double w[2];
        wind.velocity(t, d->qpos[ix.qpos_x], d->qpos[ix.qpos_z], w);
        const double va = std::hypot(d->qvel[ix.dof_x] - w[0], d->qvel[ix.dof_z] - w[1]);
        wind.update(t + dt, va, d->qpos[ix.qpos_z]);
      }
      mj_step(m.get(), d.get());
      ++steps;

      if (messages.warningCount() > 0) {
        res.status = SimStatus::MujocoWarning;
        res.message = "MuJoCo warning at " + at(t + dt) + ": " + messages.firstWarning();
        break;
      }
      bool finite = true;
      for (int k = 0; k < m->nv; ++k) finite = finite && std::isfinite(d->qpos[k]) && std::isfinite(d->qvel[k]);
      if (!finite) {
        res.status = SimStatus::Diverged;
        res.message = "the state is not finite at " + at(t + dt);
        break;
      }
      // the divergence guards, at the log rate
      if ((i + 1) % steps_per_log == 0) {
        const ReferenceSample r = ref.at(t + dt);
        const double dev = std::hypot(d->qpos[ix.qpos_x] - r.x, d->qpos[ix.qpos_z] - r.alt);
        const double speed = std::hypot(d->qvel[ix.dof_x], d->qvel[ix.dof_z]);
        if (dev > s.max_deviation_m || speed > s.max_airspeed_mps + 100) {
          char buf[160];
          std::snprintf(buf, sizeof(buf), "diverged at %s: %.0f m from the reference, ground speed %.0f m/s",
                        at(t + dt).c_str(), dev, speed);
          res.status = SimStatus::Diverged;
          res.message = buf;
          break;
        }
      }
    }
  } catch (const MujocoError& e) {
    res.status = SimStatus::MujocoError;
    res.message = e.what();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (res.status == SimStatus::Ok) {
    for (size_t i = 0; i < log.size(); ++i) {
      if (log.v[i] > s.max_airspeed_mps) {
        res.status = SimStatus::Diverged;
        res.message = "the airspeed exceeds " + std::to_string(s.max_airspeed_mps) + " m/s at " + at(log.t[i]);
        break;
      }
    }
  }
  fillTubeColumns(plan, &log);
  const double design_s = res.metrics.design_s;
  res.metrics = computeTrackingMetrics(plan, log, 1.0 / s.log_hz, ticks, sat_t, sat_m, sat_any);
  res.metrics.controller = toString(cs.type);
  res.metrics.design_s = design_s;
  res.metrics.steps = steps;
  res.metrics.steps_per_s = wall > 0 ? steps / wall : 0;
  res.metrics.real_time_factor = wall > 0 ? steps * dt / wall : 0;
  const PlanConsistency pc = planConsistency(params, plan);
  res.metrics.plan_vdot_residual_rms_g = pc.vdot_rms_g;
  res.metrics.plan_normal_residual_rms_g = pc.normal_rms_g;
  return res;
}

}  // namespace tiltwing
