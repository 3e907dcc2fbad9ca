// What `tiltwing batch` reports: each sample's verdict against the failure criteria, batch.csv
// (one row per sample and controller), the `batch` object of summary.json and the controller
// comparison table.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/batch_runner.h"
#include "eval/checks.h"
#include "eval/scenario.h"

namespace tiltwing {

/// What makes a sample fail: a simulation that does not finish, or a failed check.
struct FailureCriteria {
  std::vector<Check> checks;       // on `tracking` metrics, judged per sample
  std::vector<Check> plan_checks;  // the scenario's checks on `planner` metrics: the same for every sample
  std::string source;              // "scenario checks" or "default thresholds"
};

/// The scenario's checks if it has any, else the default thresholds of docs/evaluation.md
/// (max_alt_dev_m <= 5, max_loaded_alpha_e_deg <= 15, abs(final_ground_speed_err_mps) <= 1).
FailureCriteria failureCriteria(const Scenario& sc);

/// One controller's flights over the batch and their verdicts.
struct ControllerOutcome {
  std::string controller;
  std::vector<SampleRun> runs;                    // [sample]
  std::vector<std::vector<size_t>> failed_checks; // [sample]: indices into FailureCriteria::checks
  std::vector<bool> failed;                       // [sample]: not ok, or a check failed
};

/// Fills the verdicts of `o` (its runs set) against `criteria`.
void judgeOutcome(const FailureCriteria& criteria, const Scenario& sc, ControllerOutcome* o);

/// A batch's results, as the report needs them.
struct BatchReport {
  const Scenario* scenario = nullptr;
  uint64_t seed = 0;
  long first_sample = 0;
  int threads = 1;
  double flight_wall_s = 0;         // wall time of flySamples
  double design_wall_s = 0;         // wall time of the controller designs
  std::string plan_source;          // where the plan came from ("planned", or the --plan file)
  std::vector<BatchSample> samples;
  std::vector<ControllerOutcome> outcomes;
  FailureCriteria criteria;
  std::vector<CheckResult> plan_check_results;  // empty when not evaluated
  std::string plan_checks_note;                 // why the plan checks were not evaluated, if so
};

/// batch.csv's header line (without newline).
std::string batchCsvHeader();

/// Writes batch.csv atomically: one row per sample and controller, sample-major, so that the files
/// of disjoint sample ranges concatenate (without their headers) into the file of the whole range.
void writeBatchCsv(const std::string& path, const BatchReport& r);

/// The `batch` object of summary.json.
nlohmann::json batchSummary(const BatchReport& r);

/// Side-by-side table of the controllers (Markdown): failure rate, tube containment, mean/p95/max of
/// the key metrics.
std::string comparisonTable(const BatchReport& r);

}  // namespace tiltwing
