#include "sim/simulator.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "common/cancellation.h"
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
  // checked before the conversion: a step of 1e-300 s would overflow std::lround
  if (!(period / dt <= 1e12)) {
    char buf[200];
    std::snprintf(buf, sizeof(buf), "%s period %g s is more than 1e12 physics steps of %g s", what, period, dt);
    throw SimInputError(buf);
  }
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

namespace {

// the plan a reference can be built on, else an input error (not PlanReference's invalid_argument)
const Plan& checkedPlan(const Plan& plan) {
  if (plan.size() < 2) throw SimInputError("the plan needs at least 2 points");
  return plan;
}

}  // namespace

TrackingDesign::TrackingDesign(const mjModel* nominal, const AircraftParams& params, const Plan& plan,
                               const SimSettings& s, const ControllerSettings& cs, const ControllerRegistry& registry)
    : ref_(checkedPlan(plan)),
      s_(s),
      ix_(findAircraftIndices(nominal, "model")),
      controller_(makeController({cs, ref_, ix_, nominal, &params}, registry)) {
  if (!controller_) {
    throw SimInputError("unknown controller '" + cs.type.name + "' (expected one of: " + controllerNames(registry) + ")");
  }
  if (!(s.log_hz > 0) || !(cs.rate_hz > 0)) throw SimInputError("log and control rates must be positive");
  MujocoMessageGuard messages;
  UniqueMjModel m(mj_copyModel(nullptr, nominal));
  if (s.timestep_s > 0) m->opt.timestep = s.timestep_s;
  dt_ = m->opt.timestep;
  steps_per_tick_ = stepsPer(1.0 / cs.rate_hz, dt_, "control");
  steps_per_log_ = stepsPer(1.0 / s.log_hz, dt_, "log");
  const double t0 = ref_.startTime();
  const double t_end = ref_.endTime() + s.extra_time_s;
  // run to the first log tick at or after the end, so sim.csv keeps its fixed rate to the last row
  const double log_count = std::ceil((t_end - t0) / (steps_per_log_ * dt_) - 1e-9);
  if (!(log_count >= 0 && log_count * steps_per_log_ <= 1e12)) {
    throw SimInputError("the flight of " + std::to_string(t_end - t0) + " s is more than 1e12 physics steps");
  }
  const long log_ticks = static_cast<long>(log_count);
  n_steps_ = log_ticks * steps_per_log_;
  consistency_ = planConsistency(params, plan);

  // the controller is designed on the nominal aircraft in still air
  AeroContext ctx;
  ctx.params = params;
  ctx.ids = ix_;
  ctx.blend_speed = s.blend_speed_mps;
  AeroCallbackGuard callback(&ctx);
  const auto design_start = std::chrono::steady_clock::now();
  try {
    if (!controller_->design(m.get(), t0 + n_steps_ * dt_, &message_)) {
      status_ = SimStatus::DesignFailed;
      return;
    }
  } catch (const MujocoError& e) {
    status_ = SimStatus::MujocoError;
    message_ = std::string("while designing the controller: ") + e.what();
    return;
  }
  design_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - design_start).count();
  if (messages.warningCount() > 0) {
    status_ = SimStatus::MujocoWarning;
    message_ = "MuJoCo warning while designing the controller: " + messages.firstWarning();
  }
}

Simulator::Simulator(const mjModel* nominal, const SimSettings& s) : m_(mj_copyModel(nullptr, nominal)) {
  if (s.timestep_s > 0) m_->opt.timestep = s.timestep_s;
  d_.reset(mj_makeData(m_.get()));
}

void Simulator::run(const TrackingDesign& design, const AircraftParams& params, const WindSettings& ws,
                    SimResult* out) {
  if (ws.dryden.enabled && !(ws.dryden.sample_hz > 0)) throw SimInputError("the turbulence sample rate must be positive");
  mjModel* m = m_.get();
  mjData* d = d_.get();
  if (m->opt.timestep != design.timestep()) {
    throw SimInputError("the simulator's physics step differs from the one the controller was designed for");
  }
  const SimSettings& s = design.settings();
  const AircraftIndices& ix = design.indices();
  const Controller& controller = design.controller();
  const PlanReference& ref = design.reference();
  const Plan& plan = design.plan();
  const double dt = design.timestep();
  const long steps_per_tick = design.stepsPerTick(), steps_per_log = design.stepsPerLog();
  const long n_steps = design.steps();
  const double t0 = ref.startTime();

  SimResult& res = *out;
  res.status = design.status();
  res.message = design.message();
  res.metrics = TrackingMetrics();
  res.metrics.controller = toString(controller.settings().type);
  SimLog& log = res.log;
  for (std::vector<double>* c : log.columns()) c->clear();
  if (res.status != SimStatus::Ok) return;
  res.metrics.design_s = design.designSeconds();

  MujocoMessageGuard messages;
  WindField wind(ws);
  AeroContext ctx;
  ctx.params = params;
  ctx.ids = ix;
  ctx.blend_speed = s.blend_speed_mps;
  ctx.wind = &wind;
  AeroCallbackGuard callback(&ctx);
  // the plant's own actuator limits (a perturbed thrust limit) clamp what the nominal controller asks
  double lo[2], hi[2];
  controlRange(m, ix.act_thrust, &lo[0], &hi[0]);
  controlRange(m, ix.act_tilt, &lo[1], &hi[1]);

  // initial state from the plan's first row: air-relative velocity V0 along gamma0, theta = 0
  mj_resetData(m, d);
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

  log.reserve(static_cast<size_t>(n_steps / steps_per_log) + 2);
  // this flight's own controller state (a plugin's handle), released when the run returns or throws
  const std::unique_ptr<ControllerFlight> flight = controller.startFlight();
  ControlCommand cmd;
  long ticks = 0, sat_t = 0, sat_m = 0, sat_any = 0, steps = 0;

  const auto start = std::chrono::steady_clock::now();
  try {
    for (long i = 0; i <= n_steps; ++i) {
      const double t = t0 + i * dt;
      if (i % steps_per_tick == 0) {
        cmd = controller.command(t, d, flight.get());
        if (cmd.thrust < lo[0] || cmd.thrust > hi[0]) {
          cmd.thrust = std::clamp(cmd.thrust, lo[0], hi[0]);
          cmd.thrust_saturated = true;
        }
        if (cmd.torque < lo[1] || cmd.torque > hi[1]) {
          cmd.torque = std::clamp(cmd.torque, lo[1], hi[1]);
          cmd.torque_saturated = true;
        }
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
        mj_kinematics(m, d);
        mj_comPos(m, d);
        mj_comVel(m, d);
        double w[2];
        const AeroState a = evaluateAero(m, d, ctx, w);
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
      mj_step(m, d);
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
        throwIfCancelled("the simulation");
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
  res.metrics = computeTrackingMetrics(plan, log, 1.0 / s.log_hz, ticks, sat_t, sat_m, sat_any, params, s.metrics);
  res.metrics.controller = toString(controller.settings().type);
  res.metrics.design_s = design.designSeconds();
  res.metrics.steps = steps;
  res.metrics.steps_per_s = wall > 0 ? steps / wall : 0;
  res.metrics.real_time_factor = wall > 0 ? steps * dt / wall : 0;
  if (flight) flight->addMetrics(&res.metrics);
  res.metrics.plan_vdot_residual_rms_g = design.consistency().vdot_rms_g;
  res.metrics.plan_normal_residual_rms_g = design.consistency().normal_rms_g;
}

SimResult simulate(const mjModel* model, const AircraftParams& params, const Plan& plan, const SimSettings& s,
                   const WindSettings& ws, const ControllerSettings& cs) {
  const TrackingDesign design(model, params, plan, s, cs);
  SimResult res;
  Simulator sim(model, s);
  sim.run(design, params, ws, &res);
  return res;
}

}  // namespace tiltwing
