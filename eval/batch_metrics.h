// The per-sample numbers of a batch (the metrics columns of batch.csv) and their statistics.
#pragma once

#include <string>
#include <vector>

#include "eval/batch_runner.h"

namespace tiltwing {

/// One per-sample number: its name in batch.csv and summary.json (for a tracking metric, the name
/// of summary.json's `tracking` field, which checks refer to) and how to read it from a run.
struct BatchMetric {
  const char* name;
  double (*value)(const SampleRun& r);
  bool key;             // drawn in the histogram and comparison figures
  const char* label;    // panel title for the figures, in display units
  double display_scale; // display value = value * display_scale (e.g. J to MJ)
};

/// Every metric, in batch.csv's column order.
const std::vector<BatchMetric>& batchMetrics();

/// The metric called `name`, or null.
const BatchMetric* findBatchMetric(const std::string& name);

/// Statistics of the finite values of one metric over a set of samples.
struct MetricStats {
  long n = 0;          // finite values
  double mean = 0;
  double p95 = 0;      // 95th percentile, linear between order statistics
  double max = 0;
  double min = 0;
};

/// Statistics of `values` (non-finite values are ignored; all zero when none is left).
MetricStats metricStats(std::vector<double> values);

/// Quantile q in [0, 1] of sorted values, linear between order statistics (type 7); NaN if empty.
double quantileSorted(const std::vector<double>& sorted, double q);

}  // namespace tiltwing
