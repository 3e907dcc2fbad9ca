// Cameras that follow the aircraft: side (default), chase, and a wide fixed view of the whole flight.
#pragma once

#include <string>

#include <mujoco/mujoco.h>

namespace tiltwing {

/// Selectable camera views.
enum class CameraView {
  Side,   // from the side, following x; altitude changes move the aircraft in the frame
  Chase,  // behind and to the side, slightly above, following the aircraft
  Wide,   // fixed, showing the whole flight
};

/// The view's name as used in settings: "side", "chase", "wide".
const char* cameraViewName(CameraView v);
/// Parses "side", "chase", "wide" (also "fixed" for wide); throws std::invalid_argument listing the names.
CameraView parseCameraView(const std::string& name);

/// Horizontal and vertical extent of everything to be shown [m].
struct FlightExtent {
  double x_min = 0, x_max = 1, alt_min = 0, alt_max = 1;
};

/// What the camera sees this frame, for culling and placing labels [m].
struct ViewWindow {
  double x_lo = 0, x_hi = 0;            // scenery is added within this span (wider than the screen)
  double screen_x_lo = 0, screen_x_hi = 0;  // left and right edges of the frame at the aircraft's depth
  double screen_z_lo = 0, screen_z_hi = 0;  // bottom and top edges of the frame at the aircraft's depth
  double m_per_px = 0.03;               // size of a pixel at the aircraft's depth
  double distance = 26;                 // camera to aircraft-depth plane [m]
  double centre_x = 0, centre_z = 0;    // the camera's target
};

/// Aims an mjvCamera each frame. The side view moves vertically only when the aircraft leaves a
/// central band, so climbs and descents show as motion in the frame rather than being followed away.
class CameraRig {
 public:
  /// `aspect` is width / height of the frame; `fovy_deg` the model's vertical field of view.
  CameraRig(CameraView view, const FlightExtent& extent, double aspect, double fovy_deg);

  /// Points `cam` at the aircraft at (x, alt) for the next frame.
  void aim(double x, double alt, mjvCamera* cam);
  /// What the camera sees at its target's depth, for a frame `height_px` tall.
  ViewWindow window(int height_px) const;
  CameraView view() const { return view_; }

 private:
  CameraView view_;
  FlightExtent ext_;
  double aspect_, tan_half_fovy_;
  double distance_ = 20;
  double lookat_[3] = {0, 0, 0};
  bool first_ = true;
};

}  // namespace tiltwing
