// The one loader of the aircraft: Table I from models/vahana.xml, and clear errors for bad models.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "sim/aircraft_loader.h"

namespace tiltwing {
namespace {

const std::string kModel = std::string(TILTWING_SOURCE_DIR) + "/models/vahana.xml";

TEST(AircraftLoader, ReadsTableOne) {
  const AircraftParams p = loadAircraftParams(kModel);
  EXPECT_NEAR(p.mass, 752.2, 1e-9);
  EXPECT_NEAR(p.wing_inertia, 1100, 1e-9);
  EXPECT_NEAR(p.gravity, 9.81, 1e-12);
  EXPECT_EQ(p.wing_area, 8.93);
  EXPECT_EQ(p.disk_area, 2.83);
  EXPECT_EQ(p.prop_count, 4);
  EXPECT_EQ(p.rho, 1.225);
  EXPECT_EQ(p.b0, 0.43);
  EXPECT_EQ(p.b1, 0.11);
  EXPECT_EQ(p.a0, 0.02);
  EXPECT_EQ(p.a1, 0.004);
  EXPECT_EQ(p.a2, 7.6e-5);
  EXPECT_EQ(p.thrust_max, 8855);
  EXPECT_EQ(p.torque_min, -50);
  EXPECT_EQ(p.torque_max, 50);
  EXPECT_EQ(p.speed_max, 40);
  EXPECT_NEAR(p.accel_max, 0.3 * 9.81, 1e-12);
  EXPECT_NEAR(p.accel_min, -0.3 * 9.81, 1e-12);
  EXPECT_NEAR(p.iw_max, 100 * M_PI / 180, 1e-12);
  EXPECT_NEAR(p.alpha_min, -M_PI / 2, 1e-12);
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

TEST(AircraftLoader, MissingFileNamesIt) {
  try {
    loadAircraftParams("/nonexistent/model.xml");
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/model.xml"), std::string::npos);
  }
}

TEST(AircraftLoader, MissingNumericIsNamed) {
  std::ifstream in(kModel);
  std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string key = "<numeric name=\"aero_b0\" data=\"0.43\"/>";
  ASSERT_NE(xml.find(key), std::string::npos);
  xml.erase(xml.find(key), key.size());
  const std::string path = writeTemp("no_b0.xml", xml);
  try {
    loadAircraftParams(path);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("aero_b0"), std::string::npos) << e.what();
  }
}

TEST(AircraftLoader, MissingJointIsNamed) {
  const std::string path = writeTemp("nojoint.xml", R"(<mujoco><worldbody><body name="fuselage">
    <freejoint/><geom size="1"/></body></worldbody></mujoco>)");
  try {
    UniqueMjModel m = loadModel(path);
    readAircraftParams(m.get(), path);
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
}

}  // namespace
}  // namespace tiltwing
