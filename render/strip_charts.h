// Strip charts over the video: V, altitude and i_w against time, planned and simulated, with a
// cursor at the current time, drawn with MuJoCo's mjr_figure.
#pragma once

#include <memory>
#include <vector>

#include <mujoco/mujoco.h>

#include "planner/plan.h"
#include "render/flight_log.h"

namespace tiltwing {

/// Three mjvFigures (planned line fixed, simulated line growing to the cursor).
class StripCharts {
 public:
  StripCharts(const Plan& plan, const FlightLog& log);
  ~StripCharts();
  StripCharts(const StripCharts&) = delete;
  StripCharts& operator=(const StripCharts&) = delete;

  /// Draws the charts side by side in `band` for flight time t [s].
  void draw(const mjrRect& band, double t, const mjrContext* con);
  /// Height of the charts' band at the bottom of a frame [px].
  static int height(const mjrRect& frame);

 private:
  struct Series {
    std::vector<float> t, plan_t, plan_y, sim_y;
  };
  std::vector<Series> series_;
  std::vector<std::unique_ptr<mjvFigure>> figs_;
};

}  // namespace tiltwing
