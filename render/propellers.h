// Visual propeller spin: the prop geoms are fixed to the wing in the model, so the renderer turns
// their scene copies about the propeller axis at a rate that grows with thrust.
#pragma once

#include <vector>

#include <mujoco/mujoco.h>

namespace tiltwing {

/// Spins the geoms named prop_0, prop_1, ... (as many as exist) about the thrust axis.
class PropellerSpinner {
 public:
  /// Finds the prop geoms and the thrust axis (site thrust_site's z axis, else the wing's x axis).
  /// `thrust_max` [N] sets the rate scale.
  PropellerSpinner(const mjModel* m, double thrust_max);

  /// Advances the blade angle by one frame of `dt_play` seconds of playback at thrust T [N].
  /// The rate is in playback time, and capped below the frame rate's aliasing limit, so the
  /// blades never appear to turn backwards whatever the playback speed.
  void advance(double thrust, double dt_play);
  /// Rotates the prop geoms in the scene (call after mjv_updateScene).
  void apply(const mjData* d, mjvScene* scn) const;

  int count() const { return static_cast<int>(geoms_.size()); }
  double angle() const { return angle_; }
  void setAngle(double a) { angle_ = a; }

 private:
  std::vector<int> geoms_;
  int site_ = -1, wing_ = -1;
  double thrust_max_;
  double angle_ = 0;
};

}  // namespace tiltwing
