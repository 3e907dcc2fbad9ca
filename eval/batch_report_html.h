// report.html of `tiltwing batch`: one self-contained page (no network) with, per controller, the
// failure rate and the failures split by check, the statistics of the main metrics and their
// distributions as empirical CDFs (controllers overlaid, hover values), and the scenario, seed, sample
// range and versions. Charts, script and style are the run report's (eval/svg_chart.h, eval/html_page.h).
#pragma once

#include <string>
#include <vector>

#include "eval/batch_metrics.h"
#include "eval/batch_report.h"

namespace tiltwing {

/// The metrics the page draws, in batch.csv's order: the key ones and the angle-of-attack and
/// saturation ones.
std::vector<const BatchMetric*> batchReportMetrics();

/// The page. Throws std::invalid_argument if `r` has no scenario or its outcomes do not match its samples.
std::string batchReportHtml(const BatchReport& r);

/// Writes the page to `path` atomically (common/atomic_file.h).
void writeBatchReport(const std::string& path, const BatchReport& r);

}  // namespace tiltwing
