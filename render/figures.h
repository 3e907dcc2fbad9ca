// PNG figures of a planned and a simulated transition: the paper's Figures 3-6 and simulated
// against planned, drawn with mjr_figure through an OSMesa context.
#pragma once

#include <string>
#include <vector>

#include "planner/plan.h"
#include "render/flight_log.h"

namespace tiltwing {

/// One iteration of the planner's tube program, as the figures need it (kept apart from the
/// planner's own records so render/ does not depend on its internals).
struct IterationPoint {
  int outer = 0, inner = 0;         // outer (gamma* update) and inner (tube program) iteration
  double objective = 0;             // objective of the solve [rad^2 s]
  double tube_width_max_deg = 0;    // widest tube over the path [deg]
};

/// Size of the figures.
struct FigureSettings {
  int width = 1600;    // [px]
  int height = 1000;   // [px]
};

/// Writes into `dir` (created if needed), atomically, and returns the paths written:
///  fig3_time_histories.png  V, T, i_w with gamma and gamma*, alpha with alpha_e against time;
///  fig4_path_thrust.png     altitude against x with thrust vectors along the path;
///  fig5_tube.png            tube bounds along the plan, and the widest tube against iteration;
///  fig6_objective.png       objective against iteration;
///  sim_vs_plan.png          simulated against planned (only if `log` has rows).
/// Throws GlError if OpenGL fails, OutputError if a file cannot be written.
std::vector<std::string> writeFigures(const Plan& plan, const std::vector<IterationPoint>& iterations,
                                      const FlightLog& log, const std::string& dir,
                                      const FigureSettings& settings = {});

}  // namespace tiltwing
