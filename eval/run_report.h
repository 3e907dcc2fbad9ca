// report.html of `tiltwing run`: one self-contained page for review (no network, no CDN) holding the
// embedded video, plan-against-simulation charts as inline SVG with a small inline script for zoom and
// hover values, the metrics, the `checks:` verdict and the versions.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "planner/plan.h"
#include "sim/sim_log.h"

namespace tiltwing {

/// What the report shows; every pointer outlives the call.
struct RunReportInput {
  const nlohmann::json* summary = nullptr;  // summary.json so far: scenario, planner, tracking, checks
  const Plan* plan = nullptr;               // the planned trajectory
  const SimLog* log = nullptr;              // the simulated flight
  std::string video_file;                   // the finished MP4 to embed (empty: the run made none)
  std::string video_name;                   // its name in the run's folder, for the caption
  int max_points = 1500;                    // samples per chart line at most (the log is decimated)
};

/// The report page. Throws OutputError if the video cannot be read.
std::string runReportHtml(const RunReportInput& in);

/// Writes the report page to `path` atomically (common/atomic_file.h).
void writeRunReport(const std::string& path, const RunReportInput& in);

/// Standard base64 (RFC 4648, with padding) of `bytes`, for the embedded video.
std::string base64Encode(const std::string& bytes);

}  // namespace tiltwing
