// A simulation its caller advances one control tick at a time, as a Gymnasium-style environment's
// step() does. It is Simulator::run itself, unchanged: the flight runs on its own thread and stops
// at every control tick until the caller gives that tick's command, so the physics, wind, saturation,
// log and metrics are those of every other simulation. No Python here.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "eval/scenario.h"
#include "planner/plan.h"
#include "python/observation.h"
#include "sim/aircraft_loader.h"
#include "sim/simulator.h"

namespace tiltwing::python {

/// One control tick: the state the command is computed from and the plan's reference then.
struct Tick {
  Observation state;
  ReferenceSample reference;
  bool last = false;  // the flight's final tick: its command is logged, no physics follows
};

class SteppedSimulation {
 public:
  /// Checks `plan` against `sc` and the flight's size as `tiltwing sim` does; throws ScenarioError
  /// or PlanFileError. `plan_name` labels errors.
  SteppedSimulation(const Scenario& sc, const Plan& plan, const std::string& plan_name);
  /// Stops a flight in progress.
  ~SteppedSimulation();
  SteppedSimulation(const SteppedSimulation&) = delete;
  SteppedSimulation& operator=(const SteppedSimulation&) = delete;

  /// Starts a flight from the plan's first state (ending one in progress), with the turbulence seed
  /// `seed` if given; returns at its first tick, or when it ended before one.
  void reset(std::optional<uint64_t> seed);
  /// Holds (thrust [N], torque [N m]) for one control period; returns at the next tick or the end.
  /// Throws std::logic_error when no tick waits for a command (before reset(), after the end).
  void step(double thrust, double torque);

  /// A tick waits for its command.
  bool waiting() const { return phase_ == Phase::Waiting; }
  /// The flight ended: result() holds its status, log and metrics.
  bool finished() const { return phase_ == Phase::Finished; }
  /// The latest tick (the final one once finished).
  const Tick& tick() const { return tick_; }
  const SimResult& result() const { return result_; }
  double controlPeriod() const { return period_; }
  const Scenario& scenario() const { return sc_; }

  /// Called by the flight's controller on its thread at every tick: the command for that tick.
  ControlInputs onTick(double t, const mjData* d);

 private:
  enum class Phase { Idle, Flying, Waiting, Finished };
  void stopFlight();
  void waitForTick(std::unique_lock<std::mutex>& lock);

  Scenario sc_;
  UniqueMjModel model_;
  AircraftParams params_;
  std::unique_ptr<TrackingDesign> design_;
  std::unique_ptr<Simulator> sim_;
  double period_ = 0, t_last_ = 0;

  std::mutex mu_;
  std::condition_variable cv_;
  Phase phase_ = Phase::Idle;
  bool abort_ = false;
  ControlInputs command_;
  Tick tick_;
  SimResult result_;
  std::exception_ptr error_;
  std::thread flight_;
};

}  // namespace tiltwing::python
