// PNG figures of a Monte Carlo batch (tiltwing batch): histograms of the key metrics, the altitude
// traces of all samples over the plan's, and, for several controllers, their empirical CDFs side by
// side. Drawn with mjr_figure through an OSMesa context, like render/figures.h.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "planner/plan.h"
#include "render/figures.h"

namespace tiltwing {

/// One metric's per-sample values under one controller.
struct BatchSeries {
  std::string controller;
  std::vector<double> values;  // non-finite values are left out
};

/// One panel: a metric, with one series per controller and an optional pass threshold.
struct BatchPanel {
  std::string title;                // e.g. "max |alt - alt_ref| [m]"
  std::string name;                 // the metric's name, under the axis
  std::vector<BatchSeries> series;
  double threshold = NAN;           // drawn as a vertical line when finite
  bool threshold_both_signs = false; // a check on the magnitude: lines at -threshold and +threshold
};

/// One sample's altitude against time.
struct AltitudeTrace {
  std::vector<float> t, alt;
};

/// Everything the batch figures show.
struct BatchFigureData {
  std::string title;                                // heading, e.g. "forward_gusts: 200 samples"
  const Plan* plan = nullptr;                       // the plan the samples fly
  std::vector<std::string> controllers;             // in display order
  std::vector<BatchPanel> panels;                   // key metrics
  std::vector<std::vector<AltitudeTrace>> traces;   // [controller][sample]
};

/// Writes into `dir` (created if needed), atomically, and returns the paths written:
///  batch_histograms.png        one histogram per panel, one outline per controller;
///  batch_altitude_overlay.png  every sample's altitude against time over the plan's, one pane per controller;
///  batch_comparison.png        empirical CDFs per panel, one line per controller (only for 2+ controllers).
/// Throws GlError if OpenGL fails, OutputError if a file cannot be written.
std::vector<std::string> writeBatchFigures(const BatchFigureData& data, const std::string& dir,
                                           const FigureSettings& settings = {});

/// Histogram of `values` over [lo, hi] with `bins` equal bins: counts per bin (values outside are
/// counted in the end bins; non-finite ones are skipped).
std::vector<long> histogramCounts(const std::vector<double>& values, double lo, double hi, int bins);

}  // namespace tiltwing
