// tvlqr: the plan's feedforward plus time-varying LQR feedback.
#include "sim/controller_registry.h"

#include <algorithm>
#include <cmath>

#include "sim/plan_linearisation.h"

namespace tiltwing {

namespace {

// feedforward plus time-varying LQR feedback from mjd_transitionFD linearisations of the MuJoCo
// model along the plan (Bryson weights of ControllerSettings::weights; sim/plan_linearisation.h)
class TvlqrController : public Controller {
 public:
  explicit TvlqrController(const ControllerContext& c) : Controller(c), t0_(c.ref.startTime()) {}
  bool design(const mjModel* m, double t_end, std::string* message) override;
  ControlInputs compute(double t, const mjData* d) const override;

 private:
  double t0_ = 0;
  size_t ticks_ = 0;
  std::vector<TrackGain> gains_;  // one per tick
};

bool TvlqrController::design(const mjModel* m, double t_end, std::string* message) {
  const double h = period();
  const double ticks = std::floor((t_end - t0_) / h + 1e-9) + 1;
  if (!(ticks >= 1 && ticks <= 1e7)) {  // checked before the conversion (the gains are held in memory)
    if (message) *message = "tvlqr: " + std::to_string(ticks) + " control ticks, outside [1, 1e7]";
    return false;
  }
  ticks_ = static_cast<size_t>(ticks);
  PlanLinearisation lin;
  if (!linearisePlan(m, ref_, ix_, s_, lo_, hi_, h, ticks_, &lin, "tvlqr", message)) return false;
  return riccatiAlongPlan(lin, s_.terminal_iterations, &gains_, nullptr, "tvlqr", message);
}

ControlInputs TvlqrController::compute(double t, const mjData* d) const {
  const ReferenceSample r = ref_.at(t);
  double u[2] = {r.thrust, r.torque};
  const double h = period();
  const size_t k = std::min(ticks_ - 1, static_cast<size_t>(std::max(0.0, std::floor((t - t0_) / h + 0.5))));
  double xr[kTrackStates], e[kTrackStates];
  referenceState(ix_, r, xr);
  for (int i = 0; i < 4; ++i) {
    e[i] = d->qpos[i] - xr[i];
    e[4 + i] = d->qvel[i] - xr[4 + i];
  }
  const TrackGain& g = gains_[k];
  for (int row = 0; row < 2; ++row) {
    double acc = 0;
    for (int i = 0; i < kTrackStates; ++i) acc += g(row, i) * e[i];
    u[row] -= acc;
  }
  return {u[0], u[1]};
}

}  // namespace

std::unique_ptr<Controller> makeTvlqrController(const ControllerContext& c) {
  return std::make_unique<TvlqrController>(c);
}

}  // namespace tiltwing
