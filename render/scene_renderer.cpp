#include "render/scene_renderer.h"

#include <cstring>
#include <string>

#include "render/mj_error_scope.h"

namespace tiltwing {

namespace {

int qposOf(const mjModel* m, const char* joint) {
  return m->jnt_qposadr[requireId(m, mjOBJ_JOINT, joint, "render model")];
}

}  // namespace

SceneRenderer::SceneRenderer(const GlContext&, const mjModel* model, const SceneRendererOptions& o)
    : width_(o.width), height_(o.height) {
  if (o.width <= 0 || o.height <= 0) {
    throw GlError("SceneRenderer: size must be positive, got " + std::to_string(o.width) + "x" +
                  std::to_string(o.height));
  }
  if (o.samples < 0 || o.samples > 16) {
    throw GlError("SceneRenderer: samples must be in [0, 16], got " + std::to_string(o.samples));
  }
  MjErrorScope errors("SceneRenderer");
  model_.reset(mj_copyModel(nullptr, model));
  if (!model_) throw GlError("SceneRenderer: cannot copy the model");
  data_.reset(mj_makeData(model_.get()));
  qx_ = qposOf(model_.get(), "slide_x");
  qz_ = qposOf(model_.get(), "slide_z");
  qpitch_ = qposOf(model_.get(), "pitch");
  qtilt_ = qposOf(model_.get(), "tilt");

  // the off-screen buffer takes its size from the model, and must be set before mjr_makeContext
  mjModel* m = model_.get();
  m->vis.global.offwidth = o.width;
  m->vis.global.offheight = o.height;
  m->vis.quality.offsamples = o.samples;
  // clipping planes are fractions of the model extent; a transition spans kilometres, the model metres
  const double extent = m->stat.extent > 0 ? m->stat.extent : 1.0;
  m->vis.map.znear = static_cast<float>(0.05 / extent);
  m->vis.map.zfar = static_cast<float>(o.zfar_m / extent);

  mjv_defaultCamera(&cam_);
  mjv_defaultOption(&opt_);
  mjv_makeScene(m, &scn_, o.max_geoms);
  scene_.made = true;
  scn_.flags[mjRND_SHADOW] = o.shadows;
  scn_.flags[mjRND_REFLECTION] = o.reflections;
  mjr_makeContext(m, &con_, o.font_scale);
  context_.made = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  if (con_.currentBuffer != mjFB_OFFSCREEN) {
    throw GlError("MuJoCo: off-screen rendering is not supported by this OpenGL (" + std::string("mjr_setBuffer") +
                  " kept the window buffer)");
  }
  if (con_.offWidth < o.width || con_.offHeight < o.height) {
    throw GlError("MuJoCo: off-screen buffer is " + std::to_string(con_.offWidth) + "x" +
                  std::to_string(con_.offHeight) + ", smaller than the requested " + std::to_string(o.width) + "x" +
                  std::to_string(o.height));
  }
  flip_row_.resize(static_cast<size_t>(o.width) * 3);
  mj_forward(m, data_.get());
}

void SceneRenderer::setPose(const AircraftPose& p) {
  mjData* d = data_.get();
  d->qpos[qx_] = p.x;
  d->qpos[qz_] = p.alt;
  d->qpos[qpitch_] = p.theta;
  d->qpos[qtilt_] = p.iw;
  mj_forward(model_.get(), d);
}

void SceneRenderer::updateScene() {
  mjv_updateScene(model_.get(), data_.get(), &opt_, nullptr, &cam_, mjCAT_ALL, &scn_);
  dropped_ = 0;
}

mjvGeom* SceneRenderer::addGeom() {
  if (scn_.ngeom >= scn_.maxgeom) {
    ++dropped_;
    return nullptr;
  }
  mjvGeom* g = scn_.geoms + scn_.ngeom++;
  mjv_initGeom(g, mjGEOM_BOX, nullptr, nullptr, nullptr, nullptr);
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
  g->category = mjCAT_DECOR;
  g->segid = -1;
  return g;
}

void SceneRenderer::render() { mjr_render(viewport(), &scn_, &con_); }

void SceneRenderer::render(const mjrRect& vp) { mjr_render(vp, &scn_, &con_); }

void SceneRenderer::readPixelsBottomUp(std::uint8_t* rgb) { mjr_readPixels(rgb, nullptr, viewport(), &con_); }

void SceneRenderer::readPixels(std::uint8_t* rgb) {
  readPixelsBottomUp(rgb);
  // OpenGL's first row is the bottom one
  const size_t row = static_cast<size_t>(width_) * 3;
  for (int top = 0, bottom = height_ - 1; top < bottom; ++top, --bottom) {
    std::uint8_t* a = rgb + row * top;
    std::uint8_t* b = rgb + row * bottom;
    std::memcpy(flip_row_.data(), a, row);
    std::memcpy(a, b, row);
    std::memcpy(b, flip_row_.data(), row);
  }
}

}  // namespace tiltwing
