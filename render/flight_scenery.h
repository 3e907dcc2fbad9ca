// What the video draws into the 3D scene besides the aircraft: the planned path and its gamma
// tube, the flown trail, the thrust arrow, and distance and altitude markers.
#pragma once

#include <vector>

#include <mujoco/mujoco.h>

#include "planner/plan.h"
#include "render/camera_rig.h"
#include "render/flight_log.h"
#include "render/scene_renderer.h"

namespace tiltwing {

/// Switches and scales of the scenery.
struct ScenerySettings {
  bool path = true;                 // planned path (x, alt) as a line
  bool tube = true;                 // gamma tube as a translucent band around the path
  bool trail = true;                // flown path so far
  bool thrust_arrow = true;         // thrust vector at the centre of mass
  bool markers = true;              // distance posts and altitude lines behind the flight
  double tube_exaggeration = 0;     // the gamma tube integrated into an altitude band about the planned
                                    // trajectory, its half-widths multiplied by this (0: auto, the widest
                                    // point drawn 1 m; the real band is usually below a millimetre)
  double thrust_m_per_kN = 0.6;     // arrow length per kN of thrust (hover ~ 4.4 m) [m/kN]
  double marker_spacing_m = 10;     // distance posts every ... [m]
  double altitude_spacing_m = 5;    // altitude lines every ... [m]
};

/// Precomputed polylines of a plan and a flight, added to a SceneRenderer's scene each frame.
class FlightScenery {
 public:
  FlightScenery(const Plan& plan, const FlightLog& log, const ScenerySettings& settings);

  /// Adds the scenery for time `t` [s] of the flight with thrust T [N], culled and sized for
  /// the view; call after SceneRenderer::updateScene().
  void addTo(SceneRenderer& r, double t, double thrust, const ViewWindow& view) const;

  const ScenerySettings& settings() const { return s_; }
  /// The tube's exaggeration as drawn (the setting, or the automatic choice).
  double tubeScale() const { return tube_scale_; }

 private:
  void addPolyline(SceneRenderer& r, const std::vector<double>& x, const std::vector<double>& z, size_t end,
                   double x_lo, double x_hi, double step, float width_px, const float rgba[4]) const;
  ScenerySettings s_;
  std::vector<double> px_, pz_;            // planned path
  std::vector<double> up_z_, lo_z_;        // tube band edges (at px_)
  std::vector<double> ux_, lx_;            // their x
  double tube_scale_ = 1;                  // exaggeration of the band
  std::vector<double> tx_, tz_, tt_;       // flown trail and its times
  double z_min_ = 0, z_max_ = 0;           // altitude span of the flight, for the markers
};

}  // namespace tiltwing
