// tvlqr: the plan's feedforward plus time-varying LQR feedback.
#include "sim/controller_registry.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "common/cancellation.h"
#include "sim/aircraft_loader.h"

namespace tiltwing {

namespace {
constexpr double kDeg = M_PI / 180;
using Mat8 = Eigen::Matrix<double, 8, 8>;
using Mat82 = Eigen::Matrix<double, 8, 2>;
using Mat28 = Eigen::Matrix<double, 2, 8>;
using Mat2 = Eigen::Matrix2d;
using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// feedforward plus time-varying LQR feedback from mjd_transitionFD linearisations of the MuJoCo
// model along the plan (Bryson weights of ControllerSettings::weights)
class TvlqrController : public Controller {
 public:
  explicit TvlqrController(const ControllerContext& c) : Controller(c), t0_(c.ref.startTime()) {}
  bool design(const mjModel* m, double t_end, std::string* message) override;
  ControlInputs compute(double t, const mjData* d) const override;

 private:
  static constexpr int kNx = 8;  // 2 nv: positions x, z, theta, i_w and their rates
  static constexpr int kGainSize = 2 * kNx;
  void referenceState(const ReferenceSample& r, double x[kNx]) const;
  const double* gain(size_t k) const { return &gains_[k * kGainSize]; }
  double t0_ = 0;
  size_t ticks_ = 0;
  std::vector<double> gains_;  // (ticks x 2 x kNx) row-major
};

void TvlqrController::referenceState(const ReferenceSample& r, double x[kNx]) const {
  const int nv = 4;
  x[ix_.dof_x] = r.x;
  x[ix_.dof_z] = r.alt;
  x[ix_.dof_pitch] = 0;
  x[ix_.dof_tilt] = r.iw;
  x[nv + ix_.dof_x] = r.vx;
  x[nv + ix_.dof_z] = r.vz;
  x[nv + ix_.dof_pitch] = 0;
  x[nv + ix_.dof_tilt] = r.iw_rate;
}

bool TvlqrController::design(const mjModel* m, double t_end, std::string* message) {
  const double h = period();
  const double ticks = std::floor((t_end - t0_) / h + 1e-9) + 1;
  if (!(ticks >= 1 && ticks <= 1e7)) {  // checked before the conversion (the gains are held in memory)
    if (message) *message = "tvlqr: " + std::to_string(ticks) + " control ticks, outside [1, 1e7]";
    return false;
  }
  ticks_ = static_cast<size_t>(ticks);
  gains_.assign(ticks_ * kGainSize, 0.0);

  // linearise at the control period: one transition per tick, with the command held over it
  UniqueMjModel ml(mj_copyModel(nullptr, m));
  ml->opt.timestep = h;
  UniqueMjData dl(mj_makeData(ml.get()));
  const int nv = m->nv, nu = m->nu;
  RowMat a(2 * nv, 2 * nv), b(2 * nv, nu);
  std::vector<Mat8> as(ticks_);
  std::vector<Mat82> bs(ticks_);
  std::vector<Mat8> qs(ticks_);

  const TrackingWeights& w = s_.weights;
  Mat2 rr = Mat2::Zero();
  rr(0, 0) = 1 / (w.thrust_N * w.thrust_N);
  rr(1, 1) = 1 / (w.torque_Nm * w.torque_Nm);

  // linearisation at one tick
  auto linearise = [&](size_t k) -> bool {
    const double t = t0_ + k * h;
    const ReferenceSample r = ref_.at(t);
    double x[kNx];
    referenceState(r, x);
    mj_resetData(ml.get(), dl.get());
    for (int i = 0; i < nv; ++i) {
      dl->qpos[i] = x[i];
      dl->qvel[i] = x[nv + i];
    }
    dl->time = t;
    // keep the nominal input strictly inside the limits so both finite-difference sides are live
    const double marg = 100 * s_.fd_eps;
    const double tff = std::clamp(r.thrust, lo_[0] + marg, hi_[0] - marg);
    const double mff = std::clamp(r.torque, lo_[1] + marg, hi_[1] - marg);
    dl->ctrl[ix_.act_thrust] = tff;
    dl->ctrl[ix_.act_tilt] = mff;
    dl->ctrl[ix_.act_pitch] = mff;  // the pitch hold's feedforward is the tilt torque (see vahana.xml)
    mjd_transitionFD(ml.get(), dl.get(), s_.fd_eps, 1, a.data(), b.data(), nullptr, nullptr);
    as[k] = a;
    bs[k].col(0) = b.col(ix_.act_thrust);
    bs[k].col(1) = b.col(ix_.act_tilt) + b.col(ix_.act_pitch);
    if (!as[k].allFinite() || !bs[k].allFinite()) {
      *message = "tvlqr: the linearisation at t = " + std::to_string(t) + " s is not finite";
      return false;
    }
    return true;
  };
  const size_t every = static_cast<size_t>(std::max(1, s_.linearise_every));
  size_t prev = 0;
  if (!linearise(0)) return false;
  for (size_t k = every; prev + 1 < ticks_; k += every) {
    const size_t knot = std::min(k, ticks_ - 1);
    throwIfCancelled("the TVLQR design");  // an hour of extra_time_s is 360000 linearisations
    if (!linearise(knot)) return false;
    for (size_t j = prev + 1; j < knot; ++j) {
      const double f = double(j - prev) / double(knot - prev);
      as[j] = (1 - f) * as[prev] + f * as[knot];
      bs[j] = (1 - f) * bs[prev] + f * bs[knot];
    }
    prev = knot;
  }

  for (size_t k = 0; k < ticks_; ++k) {
    const ReferenceSample r = ref_.at(t0_ + k * h);
    // state cost in the reference path frame: rotate (x, z) errors by gamma_ref
    const double c = std::cos(r.gamma), sn = std::sin(r.gamma);
    Eigen::Matrix2d rot;
    rot << c, sn, -sn, c;  // rows: along, cross
    const Eigen::Matrix2d wp = rot.transpose() *
                               Eigen::Vector2d(1 / (w.along_m * w.along_m), 1 / (w.cross_m * w.cross_m)).asDiagonal() * rot;
    const Eigen::Matrix2d wv = rot.transpose() *
                               Eigen::Vector2d(1 / (w.speed_mps * w.speed_mps),
                                               1 / (w.normal_speed_mps * w.normal_speed_mps)).asDiagonal() * rot;
    Mat8 q = Mat8::Zero();
    const int px[2] = {ix_.dof_x, ix_.dof_z};
    for (int i = 0; i < 2; ++i) {
      for (int j = 0; j < 2; ++j) {
        q(px[i], px[j]) = wp(i, j);
        q(nv + px[i], nv + px[j]) = wv(i, j);
      }
    }
    q(ix_.dof_pitch, ix_.dof_pitch) = 1 / std::pow(w.theta_deg * kDeg, 2);
    q(ix_.dof_tilt, ix_.dof_tilt) = 1 / std::pow(w.iw_deg * kDeg, 2);
    q(nv + ix_.dof_pitch, nv + ix_.dof_pitch) = 1 / std::pow(w.theta_rate_dps * kDeg, 2);
    q(nv + ix_.dof_tilt, nv + ix_.dof_tilt) = 1 / std::pow(w.iw_rate_dps * kDeg, 2);
    qs[k] = q;
  }

  // terminal cost: the infinite-horizon (DARE) solution at the last tick, by Riccati iteration
  const size_t last = ticks_ - 1;
  Mat8 p = qs[last];
  {
    const Mat8& al = as[last];
    const Mat82& bl = bs[last];
    for (int it = 0; it < s_.terminal_iterations; ++it) {
      const Mat2 s = rr + bl.transpose() * p * bl;
      const Mat28 kk = s.ldlt().solve(bl.transpose() * p * al);
      Mat8 pn = qs[last] + al.transpose() * p * (al - bl * kk);
      pn = 0.5 * (pn + pn.transpose());
      const double change = (pn - p).norm() / std::max(1.0, pn.norm());
      p = pn;
      if (!p.allFinite()) break;
      if (change < 1e-12) break;
    }
    if (!p.allFinite()) p = qs[last];
  }
  // backward Riccati recursion along the plan
  for (size_t kk = ticks_; kk-- > 0;) {
    const Mat8& ak = as[kk];
    const Mat82& bk = bs[kk];
    const Mat2 s = rr + bk.transpose() * p * bk;
    const Mat28 gain = s.ldlt().solve(bk.transpose() * p * ak);
    if (!gain.allFinite()) {
      *message = "tvlqr: the Riccati recursion is not finite at t = " + std::to_string(t0_ + kk * h) + " s";
      return false;
    }
    Eigen::Map<Eigen::Matrix<double, 2, 8, Eigen::RowMajor>> stored(&gains_[kk * kGainSize]);
    stored = gain;
    p = qs[kk] + ak.transpose() * p * (ak - bk * gain);
    p = 0.5 * (p + p.transpose());
  }
  return true;
}

ControlInputs TvlqrController::compute(double t, const mjData* d) const {
  const ReferenceSample r = ref_.at(t);
  double u[2] = {r.thrust, r.torque};
  const double h = period();
  const size_t k = std::min(ticks_ - 1, static_cast<size_t>(std::max(0.0, std::floor((t - t0_) / h + 0.5))));
  double xr[kNx], e[kNx];
  referenceState(r, xr);
  for (int i = 0; i < 4; ++i) {
    e[i] = d->qpos[i] - xr[i];
    e[4 + i] = d->qvel[i] - xr[4 + i];
  }
  const double* g = gain(k);
  for (int row = 0; row < 2; ++row) {
    double acc = 0;
    for (int i = 0; i < kNx; ++i) acc += g[row * kNx + i] * e[i];
    u[row] -= acc;
  }
  return {u[0], u[1]};
}

}  // namespace

std::unique_ptr<Controller> makeTvlqrController(const ControllerContext& c) {
  return std::make_unique<TvlqrController>(c);
}

}  // namespace tiltwing
