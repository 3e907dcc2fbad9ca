// mpc: receding-horizon tracking of the plan. At each update (MpcSettings::update_hz) it solves an LQ
// horizon problem (sim/lq_horizon.h holds its data) from the measured state, with the planner's
// structured interior-point method (sim/structured_horizon.h) or the horizon's own Riccati IPM. The
// model is the tvlqr linearisation about the plan (sim/plan_linearisation.h) composed over one update;
// prestabilised (the default) it is tvlqr's closed loop and the problem chooses a held correction on
// top of tvlqr's feedback at every tick, so that the mpc is tvlqr wherever no limit binds. The cost
// is tvlqr's Bryson cost along the held correction's sampled trajectory plus an input-rate cost; the
// thrust and torque limits are hard, alpha_e and V (linearised about the plan) soft, and tvlqr's
// cost-to-go is the terminal cost. The first correction is held until the next update (held and with
// ancillary_feedback, plus tvlqr's gain on the error from the prediction). A solve that fails or
// overruns its budget flies tvlqr until the next update (counted as a fallback).
#include "sim/controller_registry.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "sim/aerodynamics.h"
#include "sim/lq_horizon.h"
#include "sim/plan_linearisation.h"
#include "sim/structured_horizon.h"
#include "sim/tracking_metrics.h"

namespace tiltwing {

namespace {

constexpr double kDeg = M_PI / 180;
// the horizon problem: state (x - x_ref, previous correction), inputs (dT, dM scaled, alpha_e and V
// violations), rows: T and M bounds (4), alpha_e (2), V (2), violations >= 0 (2)
constexpr int kZ = kTrackStates + kTrackInputs;
constexpr int kU = kTrackInputs + 2;
constexpr int kC = 10;
using Horizon = LqHorizon<kZ, kU, kC>;
using StructuredSolver = StructuredHorizon<kZ, kU, kC>;
constexpr double kActiveSlack = 1e-3;  // a row with slack below this (scaled units) is active

// one update interval of the plan: the model composed over its ticks and its limits
struct Knot {
  using Row = Eigen::Matrix<double, 1, kTrackStates>;
  TrackStateMat a = TrackStateMat::Identity();  // composed transition over the interval
  TrackStateMat q = TrackStateMat::Zero();      // the interval's state cost on its first state,
  TrackInputMat m = TrackInputMat::Zero();      // its cross term with the held correction and
  TrackInputCost rq = TrackInputCost::Zero();   // the correction's own share of the state cost
  TrackInputMat b = TrackInputMat::Zero();      // response to a correction held over the interval
  TrackGain k0 = TrackGain::Zero();             // prestabilised: tvlqr's gain at the first tick
  TrackStateMat p = TrackStateMat::Zero();      // tvlqr cost-to-go at the knot's first tick
  double du_lo[2] = {0, 0}, du_hi[2] = {0, 0};  // correction bounds: the range minus the feedforward
  double ae0 = 0;                               // alpha_e on the plan [rad], its gradient in the state
  Row ae_x = Row::Zero();                       // and in the thrust
  double ae_t = 0;
  double v0 = 0;                                // speed on the plan [m/s] and its gradient in the state
  Row v_x = Row::Zero();
};

class MpcController;

// one flight's MPC: the horizon solver, its warm start and the figures
class MpcFlight : public ControllerFlight {
 public:
  explicit MpcFlight(const MpcController& c);
  ControlInputs compute(double t, const mjData* d) override;
  void addMetrics(TrackingMetrics* m) const override;

 private:
  void update(size_t tick, const double e[kTrackStates]);
  const MpcController& c_;
  Horizon qp_;                  // the problem's data, and the Riccati solver
  std::unique_ptr<StructuredSolver> structured_;  // the structured solver (null: riccati)
  const Horizon::VecU& input(int k) const { return structured_ ? structured_->input(k) : qp_.input(k); }
  const Horizon::VecC& slack(int k) const { return structured_ ? structured_->slack(k) : qp_.slack(k); }
  bool have_ = false;           // a solution to warm-start from
  bool fallback_ = false;       // this update flies tvlqr
  double du_[2] = {0, 0};       // the held correction [N, N m]
  Eigen::Matrix<double, kTrackStates, 1> xhat_ = Eigen::Matrix<double, kTrackStates, 1>::Zero();  // predicted error
  double prev_[2] = {0, 0};     // the previous update's correction, scaled (input-rate cost)
  Eigen::Matrix2d r_base_ = Eigen::Matrix2d::Identity();  // the correction's input and rate cost, scaled
  std::vector<double> times_ms_;
  long fallbacks_ = 0, active_ = 0, iterations_ = 0;
};

class MpcController : public Controller {
 public:
  explicit MpcController(const ControllerContext& c)
      : Controller(c), t0_(c.ref.startTime()), params_(c.params ? *c.params : AircraftParams()) {}
  bool design(const mjModel* m, double t_end, std::string* message) override;
  // without a flight's state (no warm start, no solver) the mpc flies its fallback
  ControlInputs compute(double t, const mjData* d) const override {
    double e[kTrackStates];
    const size_t k = tick(t);
    error(t, d, e);
    return tvlqr(t, k, e);
  }
  std::unique_ptr<ControllerFlight> startFlight() const override { return std::make_unique<MpcFlight>(*this); }

 private:
  friend class MpcFlight;
  size_t tick(double t) const {
    return std::min(ticks_ - 1, static_cast<size_t>(std::max(0.0, std::floor((t - t0_) / period() + 0.5))));
  }
  void error(double t, const mjData* d, double e[kTrackStates]) const {
    double xr[kTrackStates];
    referenceState(ix_, ref_.at(t), xr);
    for (int i = 0; i < 4; ++i) {
      e[i] = d->qpos[i] - xr[i];
      e[4 + i] = d->qvel[i] - xr[4 + i];
    }
  }
  // tvlqr's law on the error e, about the plan's inputs plus `offset` (the prestabilised correction;
  // zero for the fallback, where adding it is exact)
  ControlInputs tvlqr(double t, size_t k, const double e[kTrackStates], const double offset[2] = kNoOffset) const {
    const ReferenceSample r = ref_.at(t);
    double u[2] = {r.thrust + offset[0], r.torque + offset[1]};
    for (int row = 0; row < 2; ++row) {  // summed as tvlqr_controller.cpp does: the same bits
      double acc = 0;
      for (int i = 0; i < kTrackStates; ++i) acc += gains_[k](row, i) * e[i];
      u[row] -= acc;
    }
    return {u[0], u[1]};
  }
  double alphaE(const double x[kTrackStates], double thrust) const;
  static constexpr double kNoOffset[2] = {0, 0};

  double t0_ = 0;
  AircraftParams params_;
  size_t ticks_ = 0;
  long every_ = 1;              // control ticks per update
  int stages_ = 1;              // horizon stages, one per update
  double scale_[2] = {1, 1};    // input scaling: the Bryson maxima thrust_N, torque_Nm
  std::vector<TrackGain> gains_;  // tvlqr, per tick (the fallback and the ancillary feedback)
  PlanLinearisation lin_;       // per tick: the prediction between updates
  std::vector<Knot> knots_;     // per update interval
};

double MpcController::alphaE(const double x[kTrackStates], double thrust) const {
  const double v_air[2] = {x[4 + ix_.dof_x], x[4 + ix_.dof_z]};
  return aeroForces(params_, v_air, x[ix_.dof_pitch] + x[ix_.dof_tilt], thrust, 0.05).alpha_e;
}

bool MpcController::design(const mjModel* m, double t_end, std::string* message) {
  const MpcSettings& ms = s_.mpc;
  const double h = period();
  const double ticks = std::floor((t_end - t0_) / h + 1e-9) + 1;
  if (!(ticks >= 1 && ticks <= 1e7)) {
    if (message) *message = "mpc: " + std::to_string(ticks) + " control ticks, outside [1, 1e7]";
    return false;
  }
  ticks_ = static_cast<size_t>(ticks);
  const double per_update = s_.rate_hz / ms.update_hz;
  every_ = std::lround(per_update);
  if (every_ < 1 || std::abs(every_ - per_update) > 1e-9 * per_update) {
    if (message) {
      *message = "mpc: update_hz " + std::to_string(ms.update_hz) + " does not divide the control rate " +
                 std::to_string(s_.rate_hz) + " Hz";
    }
    return false;
  }
  stages_ = std::max(1, static_cast<int>(std::lround(ms.horizon_s * ms.update_hz)));
  scale_[0] = s_.weights.thrust_N;
  scale_[1] = s_.weights.torque_Nm;

  PlanLinearisation& lin = lin_;
  if (!linearisePlan(m, ref_, ix_, s_, lo_, hi_, h, ticks_, &lin, "mpc", message)) return false;
  std::vector<TrackStateMat> p;
  if (!riccatiAlongPlan(lin, s_.terminal_iterations, &gains_, &p, "mpc", message)) return false;

  const size_t n = static_cast<size_t>(every_);
  const size_t count = (ticks_ + n - 1) / n;
  knots_.assign(count, Knot());
  for (size_t j = 0; j < count; ++j) {
    Knot& kn = knots_[j];
    kn.a.setIdentity();
    kn.b.setZero();
    kn.q.setZero();
    for (int i = 0; i < 2; ++i) {
      kn.du_lo[i] = -INFINITY;
      kn.du_hi[i] = INFINITY;
    }
    kn.m.setZero();
    kn.rq.setZero();
    kn.k0 = ms.prestabilised ? gains_[std::min(j * n, ticks_ - 1)] : TrackGain::Zero();
    // the interval's ticks; past the plan's last tick its model repeats. Tick i's state is
    // a z_0 + b u for the held correction u, so its cost is priced exactly, not at the first state.
    // Prestabilised, tick i flies u = -K_i e_i + v: the model is tvlqr's closed loop, and the input
    // cost (-K e + v)' r (-K e + v) joins the state cost, cross term and correction cost
    for (size_t i = 0; i < n; ++i) {
      const size_t k = std::min(j * n + i, ticks_ - 1);
      TrackStateMat qk = lin.q[k];
      TrackStateMat ak = lin.a[k];
      TrackInputMat cross = TrackInputMat::Zero();  // the tick's e' cross v term
      if (ms.prestabilised) {
        const TrackGain& g = gains_[k];
        qk += g.transpose() * lin.r * g;
        cross = -g.transpose() * lin.r;
        ak -= lin.b[k] * g;
        kn.rq += lin.r;
      }
      const TrackStateMat qa = qk * kn.a;
      kn.q += kn.a.transpose() * qa;
      kn.m += qa.transpose() * kn.b + kn.a.transpose() * cross;
      const TrackInputCost cb = kn.b.transpose() * cross;
      kn.rq += kn.b.transpose() * qk * kn.b + cb + cb.transpose();
      kn.b = ak * kn.b + lin.b[k];
      kn.a = ak * kn.a;
      const ReferenceSample r = ref_.at(t0_ + (j * n + i) * h);
      const double ff[2] = {r.thrust, r.torque};
      for (int u = 0; u < 2; ++u) {
        kn.du_lo[u] = std::max(kn.du_lo[u], lo_[u] - ff[u]);
        kn.du_hi[u] = std::min(kn.du_hi[u], hi_[u] - ff[u]);
      }
    }
    // a feedforward outside the range leaves no correction: keep the bounds ordered
    for (int u = 0; u < 2; ++u) {
      if (!(kn.du_lo[u] < kn.du_hi[u])) kn.du_lo[u] = kn.du_hi[u] = 0.5 * (kn.du_lo[u] + kn.du_hi[u]);
      kn.du_hi[u] += 1e-6 * scale_[u];  // a strictly positive width for the interior point
      kn.du_lo[u] -= 1e-6 * scale_[u];
    }
    kn.p = p[std::min(j * n, ticks_)];
    // alpha_e and V about the plan at the knot, by central differences
    const ReferenceSample r = ref_.at(t0_ + j * n * h);
    double x[kTrackStates];
    referenceState(ix_, r, x);
    const double thrust = std::clamp(r.thrust, lo_[0], hi_[0]);
    kn.ae0 = alphaE(x, thrust);
    for (int i = 0; i < kTrackStates; ++i) {
      const double step = 1e-6 * std::max(1.0, std::abs(x[i]));
      double xp[kTrackStates], xm[kTrackStates];
      std::copy(x, x + kTrackStates, xp);
      std::copy(x, x + kTrackStates, xm);
      xp[i] += step;
      xm[i] -= step;
      kn.ae_x(i) = (alphaE(xp, thrust) - alphaE(xm, thrust)) / (2 * step);
    }
    const double ts = 1e-6 * std::max(1.0, thrust);
    kn.ae_t = (alphaE(x, thrust + ts) - alphaE(x, thrust - ts)) / (2 * ts);
    kn.v0 = std::hypot(r.vx, r.vz);
    kn.v_x.setZero();
    if (kn.v0 > 1e-3) {
      kn.v_x(4 + ix_.dof_x) = r.vx / kn.v0;
      kn.v_x(4 + ix_.dof_z) = r.vz / kn.v0;
    }
    if (!kn.a.allFinite() || !kn.b.allFinite() || !kn.ae_x.allFinite() || !std::isfinite(kn.ae_t)) {
      if (message) *message = "mpc: the horizon model at t = " + std::to_string(t0_ + j * n * h) + " s is not finite";
      return false;
    }
  }
  return true;
}

MpcFlight::MpcFlight(const MpcController& c) : c_(c), qp_(c.stages_) {
  qp_.setStages(c.stages_);
  times_ms_.reserve(c.knots_.size() + 1);
  // the parts of every stage that do not change between updates
  const MpcSettings& ms = c.s_.mpc;
  const double dt = c.every_ * c.period();
  const double n = static_cast<double>(c.every_);
  const double rate[2] = {ms.thrust_rate_Nps, ms.torque_rate_Nmps};
  Eigen::Matrix2d s = Eigen::Matrix2d::Zero();
  for (int u = 0; u < 2; ++u) s(u, u) = n * std::pow(c.scale_[u] / (rate[u] * dt), 2);
  for (int k = 0; k < qp_.maxStages(); ++k) {
    Horizon::Stage& g = qp_.stage(k);
    g.a.setZero();
    g.b.setZero();
    g.b.block<2, 2>(kTrackStates, 0).setIdentity();  // the previous correction of the next stage
    g.q.setZero();
    g.q.block<2, 2>(kTrackStates, kTrackStates) = s;
    g.m.setZero();
    g.m.block<2, 2>(kTrackStates, 0) = -s;
    g.r.setZero();
    // the cost of a correction held over n ticks, in scaled inputs: n (u / scale)^2 per input
    // prestabilised, the correction's input cost is in the knots' own share (it includes r)
    r_base_ = (ms.prestabilised ? Eigen::Matrix2d::Zero() : Eigen::Matrix2d(n * Eigen::Matrix2d::Identity())) + s;
    g.r.block<2, 2>(0, 0) = r_base_;
    g.r(2, 2) = g.r(3, 3) = ms.soft_weight;
    g.rl.setZero();
    g.rl(2) = g.rl(3) = ms.soft_linear;
    g.cc.setZero();
    g.dd.setZero();
    g.dd(0, 0) = 1;
    g.dd(1, 0) = -1;
    g.dd(2, 1) = 1;
    g.dd(3, 1) = -1;
    g.dd(4, 2) = g.dd(5, 2) = g.dd(8, 2) = -1;  // alpha_e violation [deg]
    g.dd(6, 3) = g.dd(7, 3) = g.dd(9, 3) = -1;  // V violation [m/s]
    g.e.setZero();
  }
  qp_.terminalP().setZero();
  qp_.terminalLinear().setZero();
  if (ms.solver == MpcSolver::Structured) {
    structured_ = std::make_unique<StructuredSolver>();
    std::string error;
    // the layout is fixed by the sizes alone; a failure here is a programming error, flown as fallbacks
    if (!structured_->setup(qp_, recedingHorizonIpmSettings(), &error)) structured_.reset();
  }
}

void MpcFlight::update(size_t tick, const double e[kTrackStates]) {
  const MpcController& c = c_;
  const MpcSettings& ms = c.s_.mpc;
  const auto start = std::chrono::steady_clock::now();
  const size_t j0 = tick / static_cast<size_t>(c.every_);
  const int n = qp_.stages();
  const double ae_max = ms.alpha_e_max_deg * kDeg;
  const double v_max = c.params_.speed_max + ms.speed_margin_mps;
  for (int k = 0; k < n; ++k) {
    const Knot& kn = c.knots_[std::min(j0 + k, c.knots_.size() - 1)];
    Horizon::Stage& g = qp_.stage(k);
    g.a.block<kTrackStates, kTrackStates>(0, 0) = kn.a;
    for (int u = 0; u < 2; ++u) g.b.block<kTrackStates, 1>(0, u) = kn.b.col(u) * c.scale_[u];
    g.q.block<kTrackStates, kTrackStates>(0, 0) = kn.q;
    const Eigen::DiagonalMatrix<double, 2> scale(c.scale_[0], c.scale_[1]);
    g.m.block<kTrackStates, 2>(0, 0) = kn.m * scale;
    g.r.block<2, 2>(0, 0) = r_base_ + scale * kn.rq * scale;
    // the input's deviation from the feedforward at the interval's first tick, -K_0 e + v
    // (K_0 = 0 without prestabilisation), within the range the feedforward leaves
    for (int u = 0; u < 2; ++u) {
      g.e(2 * u) = kn.du_hi[u] / c.scale_[u];
      g.e(2 * u + 1) = -kn.du_lo[u] / c.scale_[u];
      g.cc.block<1, kTrackStates>(2 * u, 0) = -kn.k0.row(u) / c.scale_[u];
      g.cc.block<1, kTrackStates>(2 * u + 1, 0) = kn.k0.row(u) / c.scale_[u];
    }
    // alpha_e in degrees: ae0 + ae_x dx + ae_t dT - violation <= ae_max, and its mirror
    g.cc.block<1, kTrackStates>(4, 0) = (kn.ae_x - kn.ae_t * kn.k0.row(0)) / kDeg;
    g.cc.block<1, kTrackStates>(5, 0) = -(kn.ae_x - kn.ae_t * kn.k0.row(0)) / kDeg;
    g.dd(4, 0) = kn.ae_t * c.scale_[0] / kDeg;
    g.dd(5, 0) = -g.dd(4, 0);
    g.e(4) = (ae_max - kn.ae0) / kDeg;
    g.e(5) = (ae_max + kn.ae0) / kDeg;
    // V [m/s]: 0 <= v0 + v_x dx (+ violation) <= v_max
    g.cc.block<1, kTrackStates>(6, 0) = kn.v_x;
    g.cc.block<1, kTrackStates>(7, 0) = -kn.v_x;
    g.e(6) = v_max - kn.v0;
    g.e(7) = kn.v0;
    // the slack rows -violation <= 0 keep e = 0
  }
  const Knot& end = c.knots_[std::min(j0 + n, c.knots_.size() - 1)];
  qp_.terminalP().block<kTrackStates, kTrackStates>(0, 0) = end.p;
  Horizon::VecX& z0 = qp_.initialState();
  for (int i = 0; i < kTrackStates; ++i) z0(i) = e[i];
  z0(kTrackStates) = prev_[0];
  z0(kTrackStates + 1) = prev_[1];

  const bool warm = ms.warm_start && have_;
  SolveStatus status = SolveStatus::NumericalError;
  bool timed_out = false;
  int iterations = 0;
  if (ms.solver == MpcSolver::Structured) {
    if (structured_) {
      const StructuredHorizonResult res = structured_->solve(warm, ms.time_budget_ms * 1e-3, ms.max_iter);
      status = res.status;
      timed_out = res.timed_out;
      iterations = res.iterations;
    }
  } else {
    LqHorizonSettings ls;
    ls.max_iter = ms.max_iter;
    ls.time_budget_s = ms.time_budget_ms * 1e-3;
    if (warm) qp_.shift();
    const LqHorizonResult res = qp_.solve(ls, warm);
    status = res.status;
    timed_out = res.timed_out;
    iterations = res.iterations;
  }
  const double ms_taken = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (times_ms_.size() < times_ms_.capacity()) times_ms_.push_back(ms_taken);
  iterations_ += iterations;
  const bool overran = ms.time_budget_ms > 0 && ms_taken > ms.time_budget_ms;
  if (!usable(status) || timed_out || overran) {
    fallback_ = true;
    have_ = false;  // the next update starts cold
    ++fallbacks_;
    return;
  }
  fallback_ = false;
  have_ = true;
  const Horizon::VecU& u0 = input(0);
  du_[0] = u0(0) * c.scale_[0];
  du_[1] = u0(1) * c.scale_[1];
  prev_[0] = u0(0);
  prev_[1] = u0(1);
  bool active = false;
  for (int k = 0; k < n && !active; ++k) {
    const Horizon::VecC& s = slack(k);
    for (int i = 0; i < 4; ++i) active = active || s(i) < kActiveSlack;
    const Horizon::VecU& u = input(k);
    active = active || u(2) > kActiveSlack || u(3) > kActiveSlack;
  }
  active_ += active;
}

ControlInputs MpcFlight::compute(double t, const mjData* d) {
  const MpcController& c = c_;
  const size_t k = c.tick(t);
  double e[kTrackStates];
  c.error(t, d, e);
  if (k % static_cast<size_t>(c.every_) == 0 || times_ms_.empty()) update(k, e);
  if (fallback_) {
    const ControlInputs u = c.tvlqr(t, k, e);
    // the rate cost of the next update measures from the correction flown: prestabilised, tvlqr's
    // law is the feedback and the correction is zero; held, the whole feedback is the correction
    if (k % static_cast<size_t>(c.every_) == 0) {
      const ReferenceSample r = c.ref_.at(t);
      prev_[0] = c.s_.mpc.prestabilised ? 0.0 : (u.thrust - r.thrust) / c.scale_[0];
      prev_[1] = c.s_.mpc.prestabilised ? 0.0 : (u.torque - r.torque) / c.scale_[1];
    }
    return u;
  }
  if (c.s_.mpc.prestabilised) {
    // tvlqr's law at every tick, the fallback's own call so that the two cannot drift apart, about
    // the plan's inputs plus the held correction
    return c.tvlqr(t, k, e, du_);
  }
  const ReferenceSample r = c.ref_.at(t);
  double u[2] = {r.thrust + du_[0], r.torque + du_[1]};
  if (c.s_.mpc.ancillary_feedback) {
    // between updates: tvlqr's gain on the error from the horizon's own prediction, which the held
    // correction flies; zero at the update tick itself
    if (k % static_cast<size_t>(c.every_) == 0) {
      for (int i = 0; i < kTrackStates; ++i) xhat_(i) = e[i];
    } else {
      const Eigen::Vector2d du(du_[0], du_[1]);
      xhat_ = c.lin_.a[k - 1] * xhat_ + c.lin_.b[k - 1] * du;
      for (int row = 0; row < 2; ++row) {
        double acc = 0;
        for (int i = 0; i < kTrackStates; ++i) acc += c.gains_[k](row, i) * (e[i] - xhat_(i));
        u[row] -= acc;
      }
    }
  }
  return {u[0], u[1]};
}

void MpcFlight::addMetrics(TrackingMetrics* m) const {
  m->mpc_solves = static_cast<long>(times_ms_.size());
  m->mpc_fallbacks = fallbacks_;
  if (times_ms_.empty()) return;
  std::vector<double> sorted = times_ms_;
  std::sort(sorted.begin(), sorted.end());
  double sum = 0;
  for (double x : sorted) sum += x;
  const double count = static_cast<double>(sorted.size());
  m->mpc_solve_mean_ms = sum / count;
  // 99th percentile, linear between order statistics
  const double pos = 0.99 * (count - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  m->mpc_solve_p99_ms = sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
  m->mpc_solve_max_ms = sorted.back();
  m->mpc_iterations_mean = static_cast<double>(iterations_) / count;
  m->mpc_active_fraction = static_cast<double>(active_) / count;
}

}  // namespace

std::unique_ptr<Controller> makeMpcController(const ControllerContext& c) {
  return std::make_unique<MpcController>(c);
}

}  // namespace tiltwing
