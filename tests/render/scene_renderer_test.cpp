// Headless rendering of the real model: frames are not blank and change when the aircraft moves.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "render/gl_context.h"
#include "render/propellers.h"
#include "render/scene_renderer.h"
#include "sim/aircraft_loader.h"

namespace tiltwing {
namespace {

const std::string kModel = std::string(TILTWING_SOURCE_DIR) + "/models/vahana.xml";

size_t nonBlack(const std::vector<std::uint8_t>& rgb) {
  size_t n = 0;
  for (size_t i = 0; i + 2 < rgb.size(); i += 3) n += (rgb[i] | rgb[i + 1] | rgb[i + 2]) != 0;
  return n;
}

size_t differing(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  size_t n = 0;
  for (size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
  return n;
}

TEST(SceneRenderer, RendersRealModelAndFramesChangeWithPose) {
  GlContext gl;
  UniqueMjModel model = loadModel(kModel);
  SceneRendererOptions o;
  o.width = 320;
  o.height = 180;
  SceneRenderer r(gl, model.get(), o);
  r.camera().lookat[0] = 0;
  r.camera().lookat[2] = 0;
  r.camera().distance = 15;
  r.camera().azimuth = 90;
  r.camera().elevation = -5;
  std::vector<std::uint8_t> a(320 * 180 * 3), b(a.size());
  r.setPose({0, 0, 0, 80 * M_PI / 180});
  r.updateScene();
  r.render();
  r.readPixels(a.data());
  r.setPose({0.5, 0.3, 5 * M_PI / 180, 30 * M_PI / 180});
  r.updateScene();
  r.render();
  r.readPixels(b.data());
  EXPECT_GT(nonBlack(a), a.size() / 3 / 50) << "frame is (nearly) blank";
  EXPECT_GT(differing(a, b), a.size() / 200) << "moving the aircraft did not change the frame";
}

TEST(SceneRenderer, FullHdBufferIsFilledOutsideDefaultSize) {
  // without offwidth/offheight the area outside 640x480 stays black
  GlContext gl;
  UniqueMjModel model = loadModel(kModel);
  SceneRendererOptions o;
  o.width = 1280;
  o.height = 720;
  SceneRenderer r(gl, model.get(), o);
  r.camera().distance = 3;  // close enough that the fuselage fills the frame
  r.camera().azimuth = 90;
  r.setPose({});
  r.updateScene();
  r.render();
  std::vector<std::uint8_t> rgb(1280 * 720 * 3);
  r.readPixels(rgb.data());
  size_t lit = 0;
  for (int y = 0; y < 720; ++y) {
    for (int x = 700; x < 1280; ++x) lit += rgb[(y * 1280 + x) * 3] != 0;
  }
  EXPECT_GT(lit, 1000u);
}

TEST(GlContext, FailureNamesOsMesa) {
  GlContextOptions o;
  o.width = 1 << 20;  // beyond OSMESA_MAX_WIDTH
  o.height = 16;
  try {
    GlContext gl(o);
    FAIL() << "expected GlError";
  } catch (const GlError& e) {
    EXPECT_NE(std::string(e.what()).find("OSMesa"), std::string::npos) << e.what();
  }
}

TEST(GlContext, ReportsSoftwareRenderer) {
  GlContext gl;
  EXPECT_FALSE(gl.renderer().empty());
  EXPECT_NE(gl.version(), "unknown");
}

}  // namespace
}  // namespace tiltwing

namespace tiltwing {
namespace {

TEST(PropellerSpinner, TurnsThePropGeomsAboutTheThrustAxisFasterWithThrust) {
  GlContext gl;
  UniqueMjModel model = loadModel(kModel);
  PropellerSpinner props(model.get(), 8855);
  ASSERT_EQ(props.count(), 4) << "models/vahana.xml should have prop_0..prop_3";
  SceneRendererOptions o;
  o.width = 64;
  o.height = 64;
  SceneRenderer r(gl, model.get(), o);
  r.setPose({0, 0, 0, 0.5});
  r.updateScene();
  const int prop = mj_name2id(r.model(), mjOBJ_GEOM, "prop_0");
  auto find = [&]() -> mjvGeom* {
    for (int i = 0; i < r.scene().ngeom; ++i) {
      if (r.scene().geoms[i].objtype == mjOBJ_GEOM && r.scene().geoms[i].objid == prop) return &r.scene().geoms[i];
    }
    return nullptr;
  };
  ASSERT_NE(find(), nullptr);
  float before[9];
  std::copy(find()->mat, find()->mat + 9, before);
  props.advance(8855, 1.0 / 30);
  const double fast = props.angle();
  props.apply(r.data(), &r.scene());
  float moved = 0;
  for (int k = 0; k < 9; ++k) moved = std::max(moved, std::fabs(find()->mat[k] - before[k]));
  EXPECT_GT(moved, 0.1f);
  // less thrust, slower blades
  PropellerSpinner slow(model.get(), 8855);
  slow.advance(500, 1.0 / 30);
  EXPECT_LT(slow.angle(), fast);
  EXPECT_LT(fast, M_PI / 2) << "more than a quarter turn per frame would alias backwards for two blades";
}

}  // namespace
}  // namespace tiltwing
