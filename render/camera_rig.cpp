#include "render/camera_rig.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tiltwing {

namespace {

constexpr double kSideDistance = 26;   // [m]: a 7 m span fills about a third of the frame width at 16:9
constexpr double kChaseDistance = 17;  // [m]
constexpr double kBand = 0.3;          // side view: the aircraft may wander +-30% of the half height

}  // namespace

const char* cameraViewName(CameraView v) {
  switch (v) {
    case CameraView::Side: return "side";
    case CameraView::Chase: return "chase";
    case CameraView::Wide: return "wide";
  }
  return "side";
}

CameraView parseCameraView(const std::string& name) {
  if (name == "side") return CameraView::Side;
  if (name == "chase") return CameraView::Chase;
  if (name == "wide" || name == "fixed") return CameraView::Wide;
  throw std::invalid_argument("unknown camera '" + name + "' (expected side, chase or wide)");
}

CameraRig::CameraRig(CameraView view, const FlightExtent& extent, double aspect, double fovy_deg)
    : view_(view), ext_(extent), aspect_(aspect), tan_half_fovy_(std::tan(fovy_deg * M_PI / 360)) {
  if (view_ == CameraView::Side) distance_ = kSideDistance;
  if (view_ == CameraView::Chase) distance_ = kChaseDistance;
  if (view_ == CameraView::Wide) {
    // fit the whole flight with 8% margins, whichever of width and height binds
    // the text overlay covers the left ~17% of the frame: frame the flight in the rest
    const double w = std::max(ext_.x_max - ext_.x_min, 10.0) * 1.35;
    const double h = std::max(ext_.alt_max - ext_.alt_min, 5.0) * 1.3;
    distance_ = std::max(w / (2 * tan_half_fovy_ * aspect_), h / (2 * tan_half_fovy_));
  }
}

void CameraRig::aim(double x, double alt, mjvCamera* cam) {
  cam->type = mjCAMERA_FREE;
  switch (view_) {
    case CameraView::Side: {
      const double half_h = distance_ * tan_half_fovy_;
      if (first_) lookat_[2] = alt;
      // dead band: follow altitude only when the aircraft would leave the central band
      lookat_[2] = std::clamp(lookat_[2], alt - kBand * half_h, alt + kBand * half_h);
      lookat_[0] = x;
      lookat_[1] = 0;
      cam->azimuth = 90;  // looking along +y: x to the right, z up
      cam->elevation = 0;  // level: altitude lines behind the aircraft line up with it
      break;
    }
    case CameraView::Chase:
      lookat_[0] = x;
      lookat_[1] = 0;
      lookat_[2] = alt;
      cam->azimuth = 35;  // behind the aircraft and to its right
      cam->elevation = -14;
      break;
    case CameraView::Wide:
      lookat_[0] = 0.5 * (ext_.x_min + ext_.x_max) - 0.08 * std::max(ext_.x_max - ext_.x_min, 10.0);
      lookat_[1] = 0;
      lookat_[2] = 0.5 * (ext_.alt_min + ext_.alt_max);
      cam->azimuth = 90;
      cam->elevation = -3;
      break;
  }
  first_ = false;
  for (int i = 0; i < 3; ++i) cam->lookat[i] = lookat_[i];
  cam->distance = distance_;
}

ViewWindow CameraRig::window(int height_px) const {
  ViewWindow w;
  const double half_h = distance_ * tan_half_fovy_, half_w = half_h * aspect_;
  // the chase view looks obliquely and sees further ahead and behind than its frame width
  const double cull = half_w * (view_ == CameraView::Chase ? 3.0 : 1.5);
  w.x_lo = lookat_[0] - cull;
  w.x_hi = lookat_[0] + cull;
  w.screen_x_lo = lookat_[0] - half_w;
  w.screen_x_hi = lookat_[0] + half_w;
  w.screen_z_lo = lookat_[2] - half_h;
  w.screen_z_hi = lookat_[2] + half_h;
  w.m_per_px = 2 * half_h / std::max(1, height_px);
  w.distance = distance_;
  w.centre_x = lookat_[0];
  w.centre_z = lookat_[2];
  return w;
}

}  // namespace tiltwing
