// The plan as a linear time-varying model: mjd_transitionFD linearisations of the MuJoCo model about the
// plan at the control period, the Bryson tracking cost of TrackingWeights, and the backward Riccati
// recursion from a terminal DARE. Shared by the tvlqr and mpc controllers.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Dense>
#include <mujoco/mujoco.h>

#include "sim/aircraft_indices.h"
#include "sim/plan_reference.h"
#include "sim/tracking_controller.h"

namespace tiltwing {

constexpr int kTrackStates = 8;  // 2 nv: positions x, z, theta, i_w and their rates (qpos, qvel order)
constexpr int kTrackInputs = 2;  // thrust T and tilt torque M (the pitch hold gets M as feedforward)
using TrackStateMat = Eigen::Matrix<double, kTrackStates, kTrackStates>;
using TrackInputMat = Eigen::Matrix<double, kTrackStates, kTrackInputs>;
using TrackInputCost = Eigen::Matrix<double, kTrackInputs, kTrackInputs>;
using TrackGain = Eigen::Matrix<double, kTrackInputs, kTrackStates>;

/// Per-tick linear model and cost along a plan: x_{k+1} - x_ref = a_k (x_k - x_ref) + b_k (u_k - u_ff),
/// stage cost (x - x_ref)' q_k (x - x_ref) + (u - u_ff)' r (u - u_ff), tick k at t0 + k h.
struct PlanLinearisation {
  double t0 = 0, h = 0;
  std::vector<TrackStateMat> a, q;
  std::vector<TrackInputMat> b;
  TrackInputCost r = TrackInputCost::Zero();
  size_t ticks() const { return a.size(); }
};

/// The reference state of a plan sample, in the model's (qpos, qvel) order of the 4 dofs.
void referenceState(const AircraftIndices& ix, const ReferenceSample& r, double x[kTrackStates]);

/// Linearises the nominal model m about the plan at `ticks` control ticks of period h (every
/// s.linearise_every ticks, linear in between) and fills the Bryson cost of s.weights. The nominal
/// inputs are kept inside [lo, hi]. `who` prefixes the message; false if a linearisation is not finite.
bool linearisePlan(const mjModel* m, const PlanReference& ref, const AircraftIndices& ix, const ControllerSettings& s,
                   const double lo[2], const double hi[2], double h, size_t ticks, PlanLinearisation* out,
                   const char* who, std::string* message);

/// The time-varying LQR of `lin`: terminal cost from the DARE at the last tick (terminal_iterations
/// Riccati iterations), then the backward recursion. Fills gains (ticks) and, if not null, the
/// cost-to-go matrices P_k (ticks + 1, P_ticks the terminal one). False if the recursion is not finite.
bool riccatiAlongPlan(const PlanLinearisation& lin, int terminal_iterations, std::vector<TrackGain>* gains,
                      std::vector<TrackStateMat>* cost_to_go, const char* who, std::string* message);

}  // namespace tiltwing
