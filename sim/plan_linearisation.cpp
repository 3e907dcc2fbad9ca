#include "sim/plan_linearisation.h"

#include <algorithm>
#include <cmath>

#include "common/cancellation.h"
#include "sim/aircraft_loader.h"

namespace tiltwing {

namespace {
constexpr double kDeg = M_PI / 180;
using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
}  // namespace

void referenceState(const AircraftIndices& ix, const ReferenceSample& r, double x[kTrackStates]) {
  const int nv = 4;
  x[ix.dof_x] = r.x;
  x[ix.dof_z] = r.alt;
  x[ix.dof_pitch] = 0;
  x[ix.dof_tilt] = r.iw;
  x[nv + ix.dof_x] = r.vx;
  x[nv + ix.dof_z] = r.vz;
  x[nv + ix.dof_pitch] = 0;
  x[nv + ix.dof_tilt] = r.iw_rate;
}

bool linearisePlan(const mjModel* m, const PlanReference& ref, const AircraftIndices& ix, const ControllerSettings& s,
                   const double lo[2], const double hi[2], double h, size_t ticks, PlanLinearisation* out,
                   const char* who, std::string* message) {
  PlanLinearisation& lin = *out;
  lin.t0 = ref.startTime();
  lin.h = h;
  lin.a.assign(ticks, TrackStateMat::Zero());
  lin.b.assign(ticks, TrackInputMat::Zero());
  lin.q.assign(ticks, TrackStateMat::Zero());
  const double t0 = lin.t0;

  // linearise at the control period: one transition per tick, with the command held over it
  UniqueMjModel ml(mj_copyModel(nullptr, m));
  ml->opt.timestep = h;
  UniqueMjData dl(mj_makeData(ml.get()));
  const int nv = m->nv, nu = m->nu;
  RowMat a(2 * nv, 2 * nv), b(2 * nv, nu);

  const TrackingWeights& w = s.weights;
  lin.r.setZero();
  lin.r(0, 0) = 1 / (w.thrust_N * w.thrust_N);
  lin.r(1, 1) = 1 / (w.torque_Nm * w.torque_Nm);

  // linearisation at one tick
  auto linearise = [&](size_t k) -> bool {
    const double t = t0 + k * h;
    const ReferenceSample r = ref.at(t);
    double x[kTrackStates];
    referenceState(ix, r, x);
    mj_resetData(ml.get(), dl.get());
    for (int i = 0; i < nv; ++i) {
      dl->qpos[i] = x[i];
      dl->qvel[i] = x[nv + i];
    }
    dl->time = t;
    // keep the nominal input strictly inside the limits so both finite-difference sides are live
    const double marg = 100 * s.fd_eps;
    const double tff = std::clamp(r.thrust, lo[0] + marg, hi[0] - marg);
    const double mff = std::clamp(r.torque, lo[1] + marg, hi[1] - marg);
    dl->ctrl[ix.act_thrust] = tff;
    dl->ctrl[ix.act_tilt] = mff;
    dl->ctrl[ix.act_pitch] = mff;  // the pitch hold's feedforward is the tilt torque (see vahana.xml)
    mjd_transitionFD(ml.get(), dl.get(), s.fd_eps, 1, a.data(), b.data(), nullptr, nullptr);
    lin.a[k] = a;
    lin.b[k].col(0) = b.col(ix.act_thrust);
    lin.b[k].col(1) = b.col(ix.act_tilt) + b.col(ix.act_pitch);
    if (!lin.a[k].allFinite() || !lin.b[k].allFinite()) {
      *message = std::string(who) + ": the linearisation at t = " + std::to_string(t) + " s is not finite";
      return false;
    }
    return true;
  };
  const size_t every = static_cast<size_t>(std::max(1, s.linearise_every));
  size_t prev = 0;
  if (!linearise(0)) return false;
  for (size_t k = every; prev + 1 < ticks; k += every) {
    const size_t knot = std::min(k, ticks - 1);
    throwIfCancelled("the controller design");  // an hour of extra_time_s is 360000 linearisations
    if (!linearise(knot)) return false;
    for (size_t j = prev + 1; j < knot; ++j) {
      const double f = double(j - prev) / double(knot - prev);
      lin.a[j] = (1 - f) * lin.a[prev] + f * lin.a[knot];
      lin.b[j] = (1 - f) * lin.b[prev] + f * lin.b[knot];
    }
    prev = knot;
  }

  for (size_t k = 0; k < ticks; ++k) {
    const ReferenceSample r = ref.at(t0 + k * h);
    // state cost in the reference path frame: rotate (x, z) errors by gamma_ref
    const double c = std::cos(r.gamma), sn = std::sin(r.gamma);
    Eigen::Matrix2d rot;
    rot << c, sn, -sn, c;  // rows: along, cross
    const Eigen::Matrix2d wp = rot.transpose() *
                               Eigen::Vector2d(1 / (w.along_m * w.along_m), 1 / (w.cross_m * w.cross_m)).asDiagonal() * rot;
    const Eigen::Matrix2d wv = rot.transpose() *
                               Eigen::Vector2d(1 / (w.speed_mps * w.speed_mps),
                                               1 / (w.normal_speed_mps * w.normal_speed_mps)).asDiagonal() * rot;
    TrackStateMat& q = lin.q[k];
    q.setZero();
    const int px[2] = {ix.dof_x, ix.dof_z};
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        q(px[i], px[j]) = wp(i, j);
        q(nv + px[i], nv + px[j]) = wv(i, j);
      }
    }
    q(ix.dof_pitch, ix.dof_pitch) = 1 / std::pow(w.theta_deg * kDeg, 2);
    q(ix.dof_tilt, ix.dof_tilt) = 1 / std::pow(w.iw_deg * kDeg, 2);
    q(nv + ix.dof_pitch, nv + ix.dof_pitch) = 1 / std::pow(w.theta_rate_dps * kDeg, 2);
    q(nv + ix.dof_tilt, nv + ix.dof_tilt) = 1 / std::pow(w.iw_rate_dps * kDeg, 2);
  }
  return true;
}

bool riccatiAlongPlan(const PlanLinearisation& lin, int terminal_iterations, std::vector<TrackGain>* gains,
                      std::vector<TrackStateMat>* cost_to_go, const char* who, std::string* message) {
  const size_t ticks = lin.ticks();
  gains->assign(ticks, TrackGain::Zero());
  if (cost_to_go) cost_to_go->assign(ticks + 1, TrackStateMat::Zero());
  const TrackInputCost& rr = lin.r;
  // terminal cost: the infinite-horizon (DARE) solution at the last tick, by Riccati iteration
  const size_t last = ticks - 1;
  TrackStateMat p = lin.q[last];
  {
    const TrackStateMat& al = lin.a[last];
    const TrackInputMat& bl = lin.b[last];
    for (int it = 0; it < terminal_iterations; ++it) {
      const TrackInputCost s = rr + bl.transpose() * p * bl;
      const TrackGain kk = s.ldlt().solve(bl.transpose() * p * al);
      TrackStateMat pn = lin.q[last] + al.transpose() * p * (al - bl * kk);
      pn = 0.5 * (pn + pn.transpose());
      const double change = (pn - p).norm() / std::max(1.0, pn.norm());
      p = pn;
      if (!p.allFinite()) break;
      if (change < 1e-12) break;
    }
    if (!p.allFinite()) p = lin.q[last];
  }
  if (cost_to_go) (*cost_to_go)[ticks] = p;
  // backward Riccati recursion along the plan
  for (size_t kk = ticks; kk-- > 0;) {
    const TrackStateMat& ak = lin.a[kk];
    const TrackInputMat& bk = lin.b[kk];
    const TrackInputCost s = rr + bk.transpose() * p * bk;
    const TrackGain gain = s.ldlt().solve(bk.transpose() * p * ak);
    if (!gain.allFinite()) {
      *message = std::string(who) + ": the Riccati recursion is not finite at t = " +
                 std::to_string(lin.t0 + kk * lin.h) + " s";
      return false;
    }
    (*gains)[kk] = gain;
    p = lin.q[kk] + ak.transpose() * p * (ak - bk * gain);
    p = 0.5 * (p + p.transpose());
    if (cost_to_go) (*cost_to_go)[kk] = p;
  }
  return true;
}

}  // namespace tiltwing
