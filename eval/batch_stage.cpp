#include "eval/batch_stage.h"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <set>

#include "eval/plan_stage.h"
#include "eval/sim_stage.h"
#include "eval/summary.h"
#include "common/format.h"
#include "planner/plan_csv.h"

namespace tiltwing {

std::optional<NominalPlan> nominalPlan(const Scenario& sc, const AircraftParams& params, const std::string& plan_file) {
  NominalPlan p;
  if (!plan_file.empty()) {
    p.plan = readPlanCsv(plan_file);
    checkPlanMatchesScenario(p.plan, sc, plan_file);
    p.source = plan_file;
    // `tiltwing plan` writes summary.json beside plan.csv: its planner object, if it is there
    const std::filesystem::path dir = std::filesystem::path(plan_file).parent_path();
    const nlohmann::json s = readSummary(dir.empty() ? "." : dir.string());
    if (s.contains("planner")) p.planner = s["planner"];
    return p;
  }
  const PlanResult r = runPlanStage(sc, params);
  if (!usable(r.status)) {
    std::cerr << "error: " << planFailureMessage(r, sc) << "\n";
    return std::nullopt;
  }
  p.plan = r.plan;
  p.planner = plannerSummary(r, sc);
  p.source = "planned";
  return p;
}

std::vector<ControllerType> batchControllers(const Scenario& sc, const std::vector<ControllerType>& cli) {
  if (!cli.empty()) return cli;
  if (!sc.batch.controllers.empty()) return sc.batch.controllers;
  return {sc.controller.type};
}

std::unique_ptr<TrackingDesign> designController(const mjModel* nominal, const AircraftParams& params,
                                                 const Plan& plan, const Scenario& sc, const ControllerSettings& c) {
  checkSimulationSize(sc, plan, c, nominal->opt.timestep);  // every sample flies as long as the plan
  try {
    return std::make_unique<TrackingDesign>(nominal, params, plan, sc.sim, c);
  } catch (const SimInputError& e) {
    throw ScenarioError(sc.file + ": simulator settings: " + e.what());
  }
}

void checkBatchSize(const Scenario& sc, const Plan& plan, double model_timestep_s, double flights,
                    const std::string& flights_name, bool traces) {
  // the products, as doubles: 1e8 samples x 2 controllers x 2e5 steps overflows nothing here
  constexpr double kMaxSteps = 1e11, kMaxTracePoints = 5e7;
  const double flight = plan.t.back() - plan.t.front() + sc.sim.extra_time_s;
  const double dt = sc.sim.timestep_s > 0 ? sc.sim.timestep_s : model_timestep_s;
  const double steps = flights * (flight / dt);
  if (!(steps <= kMaxSteps)) {
    throw ScenarioError(sc.file + ": " + flights_name + " flights of " + strprintf("%g", flight) + " s at a step of " +
                        strprintf("%g", dt) + " s are " + strprintf("%g", steps) +
                        " physics steps, more than the limit of " + strprintf("%g", kMaxSteps) + "; use fewer samples");
  }
  const double points = flights * (flight * sc.batch.trace_hz + 1);
  if (traces && sc.batch.trace_hz > 0 && !(points <= kMaxTracePoints)) {
    throw ScenarioError(sc.file + ": " + flights_name + " flights at batch.trace_hz = " +
                        strprintf("%g", sc.batch.trace_hz) + " keep " + strprintf("%g", points) +
                        " altitude-trace points, more than the limit of " + strprintf("%g", kMaxTracePoints) +
                        "; use fewer samples or a lower batch.trace_hz (0: none)");
  }
}

std::vector<BatchSample> drawSamples(const Scenario& sc, uint64_t seed, long first, long count) {
  std::vector<BatchSample> s;
  s.reserve(static_cast<size_t>(count));
  for (long i = 0; i < count; ++i) s.push_back(drawSample(sc.batch, sc.wind, seed, first + i));
  return s;
}

bool flyBatch(const Scenario& sc, const BatchFlights& in, BatchReport* report, std::string* error,
              const std::function<void(long, long)>& progress) {
  using Clock = std::chrono::steady_clock;
  const auto since = [](Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); };
  BatchReport& r = *report;
  r.scenario = &sc;
  r.seed = in.seed;
  r.first_sample = in.first;
  r.threads = workerCount(in.threads, static_cast<size_t>(in.samples));
  r.plan_source = in.plan_source;
  r.criteria = failureCriteria(sc);

  // the controllers are designed once, on the nominal model: the samples test that design
  const auto design_start = Clock::now();
  std::vector<std::unique_ptr<TrackingDesign>> designs;
  FlightJob job;
  for (const ControllerType& t : in.controllers) {
    ControllerSettings c = sc.controller;
    c.type = t;
    designs.push_back(designController(in.nominal, in.params, *in.plan, sc, c));
    if (designs.back()->status() != SimStatus::Ok) {
      *error = sc.file + ": the " + t.name + " design failed (" + toString(designs.back()->status()) +
               "): " + designs.back()->message();
      return false;
    }
    job.designs.push_back(designs.back().get());
  }
  r.design_wall_s = since(design_start);

  r.samples = drawSamples(sc, in.seed, in.first, in.samples);
  job.nominal = in.nominal;
  job.params = in.params;
  job.sim = sc.sim;
  job.samples = &r.samples;
  job.threads = in.threads;
  job.trace_hz = sc.batch.trace_hz;
  job.tube_min_speed_mps = sc.batch.tube_min_speed_mps;
  const auto fly_start = Clock::now();
  std::vector<std::vector<SampleRun>> runs = flySamples(job, progress);
  r.flight_wall_s = since(fly_start);
  for (size_t c = 0; c < in.controllers.size(); ++c) {
    ControllerOutcome o;
    o.controller = in.controllers[c].name;
    o.runs = std::move(runs[c]);
    judgeOutcome(r.criteria, sc, &o);
    r.outcomes.push_back(std::move(o));
  }
  if (!r.criteria.plan_checks.empty()) {
    if (in.planner.is_null()) {
      r.plan_checks_note = "the plan has no planner summary (a plan file without a summary.json beside it)";
    } else {
      const nlohmann::json s = {{"planner", in.planner}};
      for (const Check& c : r.criteria.plan_checks) r.plan_check_results.push_back(evaluateCheck(c, s));
    }
  }
  return true;
}

}  // namespace tiltwing
