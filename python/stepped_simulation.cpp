#include "python/stepped_simulation.h"

#include <stdexcept>

#include "eval/sim_stage.h"
#include "sim/controller_registry.h"

namespace tiltwing::python {

namespace {

// unwinds Simulator::run when the caller ends a flight early; not a std::exception, so that no
// handler on the way mistakes it for an error
struct FlightAborted {};

constexpr const char* kSteppedName = "stepped";

// the simulation whose design is being made on this thread (the registry's make functions are plain
// function pointers, so the one argument they lack travels here)
thread_local SteppedSimulation* t_owner = nullptr;

// the controller of a stepped flight: each tick's command is the caller's
class SteppedController : public Controller {
 public:
  SteppedController(const ControllerContext& c, SteppedSimulation* owner) : Controller(c), owner_(owner) {}
  bool design(const mjModel*, double, std::string*) override { return true; }
  ControlInputs compute(double t, const mjData* d) const override { return owner_->onTick(t, d); }

 private:
  SteppedSimulation* owner_;
};

std::unique_ptr<Controller> makeSteppedController(const ControllerContext& c) {
  return std::make_unique<SteppedController>(c, t_owner);
}

}  // namespace

SteppedSimulation::SteppedSimulation(const Scenario& sc, const Plan& plan, const std::string& plan_name)
    : sc_(sc), model_(loadModel(sc.aircraft)) {
  checkPlanMatchesScenario(plan, sc, plan_name);
  ControllerSettings cs = sc.controller;
  cs.type.name = kSteppedName;
  checkSimulationSize(sc, plan, cs, model_->opt.timestep);
  params_ = readAircraftParams(model_.get(), sc.aircraft);
  const ControllerRegistry registry = {{kSteppedName, &makeSteppedController}};
  try {
    t_owner = this;
    design_ = std::make_unique<TrackingDesign>(model_.get(), params_, plan, sc.sim, cs, registry);
    t_owner = nullptr;
    sim_ = std::make_unique<Simulator>(model_.get(), sc.sim);
  } catch (const SimInputError& e) {
    t_owner = nullptr;
    throw ScenarioError(sc.file + ": simulator settings: " + e.what());
  } catch (...) {
    t_owner = nullptr;
    throw;
  }
  period_ = 1.0 / cs.rate_hz;
  t_last_ = design_->reference().startTime() + design_->steps() * design_->timestep();
}

SteppedSimulation::~SteppedSimulation() { stopFlight(); }

void SteppedSimulation::stopFlight() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    abort_ = true;
    cv_.notify_all();
  }
  if (flight_.joinable()) flight_.join();
  std::lock_guard<std::mutex> lock(mu_);
  abort_ = false;
  phase_ = Phase::Idle;
}

void SteppedSimulation::reset(std::optional<uint64_t> seed) {
  stopFlight();
  WindSettings wind = sc_.wind;
  if (seed) wind.dryden.seed = *seed;
  std::unique_lock<std::mutex> lock(mu_);
  phase_ = Phase::Flying;
  error_ = nullptr;
  tick_ = Tick();
  command_ = ControlInputs();
  flight_ = std::thread([this, wind] {
    std::exception_ptr error;
    try {
      sim_->run(*design_, params_, wind, &result_);
    } catch (const FlightAborted&) {
    } catch (...) {
      error = std::current_exception();
    }
    std::lock_guard<std::mutex> done(mu_);
    error_ = error;
    phase_ = Phase::Finished;
    cv_.notify_all();
  });
  waitForTick(lock);
}

void SteppedSimulation::step(double thrust, double torque) {
  std::unique_lock<std::mutex> lock(mu_);
  if (phase_ == Phase::Finished) throw std::logic_error("the flight has ended: call reset() to start another");
  if (phase_ != Phase::Waiting) throw std::logic_error("no flight: call reset() before step()");
  command_ = {thrust, torque};
  phase_ = Phase::Flying;
  cv_.notify_all();
  waitForTick(lock);
}

void SteppedSimulation::waitForTick(std::unique_lock<std::mutex>& lock) {
  cv_.wait(lock, [this] { return phase_ == Phase::Waiting || phase_ == Phase::Finished; });
  if (phase_ == Phase::Finished && error_) {
    std::exception_ptr e = error_;
    error_ = nullptr;
    std::rethrow_exception(e);
  }
}

ControlInputs SteppedSimulation::onTick(double t, const mjData* d) {
  std::unique_lock<std::mutex> lock(mu_);
  if (abort_) throw FlightAborted();
  tick_.state = observe(t, d, design_->indices());
  tick_.reference = design_->reference().at(t);
  tick_.last = t >= t_last_ - 0.5 * design_->timestep();
  // the final tick's command is only logged: the previous one is held rather than asked for
  if (tick_.last) return command_;
  phase_ = Phase::Waiting;
  cv_.notify_all();
  cv_.wait(lock, [this] { return phase_ == Phase::Flying || abort_; });
  if (abort_) throw FlightAborted();
  return command_;
}

}  // namespace tiltwing::python
