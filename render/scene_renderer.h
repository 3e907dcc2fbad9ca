// MuJoCo's renderer on an off-screen framebuffer: the aircraft model posed by kinematics only,
// extra geoms added by the caller, and the pixels read back top-down.
#pragma once

#include <cstdint>
#include <vector>

#include <mujoco/mujoco.h>

#include "render/gl_context.h"
#include "sim/aircraft_loader.h"

namespace tiltwing {

/// Options of a SceneRenderer.
struct SceneRendererOptions {
  int width = 1280;          // framebuffer width [px]
  int height = 720;          // framebuffer height [px]
  int samples = 4;           // multisample anti-aliasing (m->vis.quality.offsamples); 0 = off
  int font_scale = mjFONTSCALE_150;  // mjtFontScale of overlay and figure text
  int max_geoms = 4000;      // capacity of the scene: model geoms plus added ones
  bool shadows = false;      // shadow pass (about halves the frame rate on llvmpipe)
  bool reflections = false;  // reflection pass
  double zfar_m = 5000;      // far clipping distance [m]; long transitions need a far plane
};

/// Pose of the aircraft: the model's four joints.
struct AircraftPose {
  double x = 0;      // slide_x [m]
  double alt = 0;    // slide_z [m], up
  double theta = 0;  // pitch [rad], nose up
  double iw = 0;     // tilt [rad], 90 deg = propeller axis up
};

/// Owns a copy of the model (its visual settings are changed), an mjData for kinematics,
/// and the mjvScene/mjrContext pair. Needs a current GlContext for its whole life.
class SceneRenderer {
 public:
  /// Copies `model`, sets the off-screen size and samples, makes the scene and GL context;
  /// throws GlError if MuJoCo cannot create or select the off-screen buffer.
  SceneRenderer(const GlContext& gl, const mjModel* model, const SceneRendererOptions& options = {});
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Sets the joints and runs mj_forward (kinematics only; nothing is integrated).
  void setPose(const AircraftPose& pose);
  /// Rebuilds the scene from the model and the camera (mjv_updateScene); clears added geoms.
  void updateScene();
  /// Next free scene geom, initialised as an opaque decor box; nullptr if the scene is full.
  mjvGeom* addGeom();
  /// Renders the scene to the whole framebuffer.
  void render();
  /// Renders the scene into part of the framebuffer (pixels, origin bottom left).
  void render(const mjrRect& viewport);
  /// Reads the framebuffer as RGB24, rows top-down (flipped from OpenGL's bottom-up order).
  void readPixels(std::uint8_t* rgb);
  /// Reads the framebuffer as RGB24 in OpenGL's bottom-up row order (no flip, for encoders that flip).
  void readPixelsBottomUp(std::uint8_t* rgb);

  int width() const { return width_; }
  int height() const { return height_; }
  mjrRect viewport() const { return {0, 0, width_, height_}; }
  const mjModel* model() const { return model_.get(); }
  const mjData* data() const { return data_.get(); }
  mjvCamera& camera() { return cam_; }
  mjvOption& option() { return opt_; }
  mjvScene& scene() { return scn_; }
  const mjrContext& context() const { return con_; }
  /// Geoms dropped because the scene was full since the last updateScene().
  int droppedGeoms() const { return dropped_; }

 private:
  UniqueMjModel model_;
  UniqueMjData data_;
  int width_, height_;
  int qx_, qz_, qpitch_, qtilt_;  // qpos addresses of the four joints
  // RAII holders, so a constructor that throws half-way still frees what it made
  struct Scene {
    mjvScene s;
    bool made = false;
    Scene() { mjv_defaultScene(&s); }
    ~Scene() { if (made) mjv_freeScene(&s); }
  };
  struct Context {
    mjrContext c;
    bool made = false;
    Context() { mjr_defaultContext(&c); }
    ~Context() { if (made) mjr_freeContext(&c); }
  };
  mjvCamera cam_;
  mjvOption opt_;
  Scene scene_;
  Context context_;
  mjvScene& scn_ = scene_.s;
  mjrContext& con_ = context_.c;
  int dropped_ = 0;
  std::vector<std::uint8_t> flip_row_;
};

}  // namespace tiltwing
