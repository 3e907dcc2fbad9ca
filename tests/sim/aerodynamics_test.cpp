// The world-frame lift and drag of sim/aerodynamics.h against values computed by hand (Python, from
// (9)-(12) with Table I), and the low-speed blend.
#include <cmath>

#include <gtest/gtest.h>

#include "planner/aircraft_params.h"
#include "sim/aerodynamics.h"

namespace tiltwing {
namespace {

struct HandCase {
  double v, gamma, alpha, thrust;
  double ve, alpha_e, lift, drag, fx, fz;
};

// Computed independently: ve = sqrt(V^2 + 2T/(rho A n)), alpha_e = asin(V/ve sin alpha), slopes per
// degree, F = L (-sin g, cos g) - D (cos g, sin g).
const HandCase kCases[] = {
    {20, 0.1, 0.2, 2000, 26.2384184824, 0.15201876386, 5227.02732659, 228.216694097, -748.908558131, 5178.13030967},
    {35, -0.05, 6 * M_PI / 180, 800, 36.6112256252, 0.100095323885, 7777.53281303, 333.137081977, 55.9938815984,
     7784.46283685},
    {0.5, 0, 85 * M_PI / 180, 7000, 31.7779973503, 0.0156749256883, 2920.75612397, 130.650245444, -130.650245444,
     2920.75612397},
};

TEST(SimAerodynamics, LiftDragWorldMatchesHandValues) {
  const AircraftParams p;
  for (const auto& c : kCases) {
    const AeroState s = liftDragWorld(p, c.v, c.gamma, c.alpha, c.thrust);
    EXPECT_NEAR(s.ve, c.ve, 1e-8);
    EXPECT_NEAR(s.alpha_e, c.alpha_e, 1e-10);
    EXPECT_NEAR(s.lift, c.lift, 1e-6);
    EXPECT_NEAR(s.drag, c.drag, 1e-7);
    EXPECT_NEAR(s.force[0], c.fx, 1e-6);
    EXPECT_NEAR(s.force[1], c.fz, 1e-6);
  }
}

TEST(SimAerodynamics, LiftIsPerpendicularAndDragOpposite) {
  const AircraftParams p;
  const double v_air[2] = {18, -4};
  const AeroState s = aeroForces(p, v_air, 0.4, 3000, 0.05);
  const double v = std::hypot(v_air[0], v_air[1]);
  // the force's component along the velocity is -D, across it (rotated +90 deg) is +L
  EXPECT_NEAR((s.force[0] * v_air[0] + s.force[1] * v_air[1]) / v, -s.drag, 1e-9);
  EXPECT_NEAR((-s.force[0] * v_air[1] + s.force[1] * v_air[0]) / v, s.lift, 1e-9);
  EXPECT_NEAR(s.alpha, 0.4 - std::atan2(-4, 18), 1e-15);
}

TEST(SimAerodynamics, VectorFormEqualsPolarFormAboveBlendSpeed) {
  const AircraftParams p;
  const double v_air[2] = {20 * std::cos(0.1), 20 * std::sin(0.1)};
  const AeroState a = aeroForces(p, v_air, 0.3, 2000, 0.05);
  const AeroState b = liftDragWorld(p, 20, 0.1, 0.2, 2000);
  EXPECT_NEAR(a.force[0], b.force[0], 1e-9);
  EXPECT_NEAR(a.force[1], b.force[1], 1e-9);
  EXPECT_NEAR(a.alpha, 0.2, 1e-14);
}

TEST(SimAerodynamics, ZeroAirspeedIsFiniteAndUsesTheWake) {
  const AircraftParams p;
  const double chord = 80 * M_PI / 180, thrust = 7000;
  const double zero[2] = {0, 0};
  const AeroState s = aeroForces(p, zero, chord, thrust, 0.05);
  ASSERT_TRUE(std::isfinite(s.force[0]) && std::isfinite(s.force[1]));
  EXPECT_EQ(s.alpha_e, 0);
  EXPECT_NEAR(s.gamma, chord, 1e-15);
  // lift b0 q S perpendicular to the propeller axis, drag a0 q S along -axis
  const double q = 0.5 * 1.225 * 8.93 * 2 * thrust / (1.225 * 2.83 * 4);
  EXPECT_NEAR(s.lift, q * 0.43, 1e-9);
  EXPECT_NEAR(s.force[0], -q * 0.43 * std::sin(chord) - q * 0.02 * std::cos(chord), 1e-9);
}

TEST(SimAerodynamics, BlendIsContinuous) {
  const AircraftParams p;
  const double chord = 1.2, vb = 0.05;
  // just below and at the blend speed, and near zero, the force changes little
  for (double dir : {0.0, 2.0, -2.5}) {
    const double a[2] = {vb * (1 - 1e-9) * std::cos(dir), vb * (1 - 1e-9) * std::sin(dir)};
    const double b[2] = {vb * std::cos(dir), vb * std::sin(dir)};
    const AeroState sa = aeroForces(p, a, chord, 5000, vb), sb = aeroForces(p, b, chord, 5000, vb);
    EXPECT_NEAR(sa.force[0], sb.force[0], 1e-3);
    EXPECT_NEAR(sa.force[1], sb.force[1], 1e-3);
    const double c[2] = {1e-9 * std::cos(dir), 1e-9 * std::sin(dir)}, z[2] = {0, 0};
    const AeroState sc = aeroForces(p, c, chord, 5000, vb), sz = aeroForces(p, z, chord, 5000, vb);
    EXPECT_NEAR(sc.force[0], sz.force[0], 1e-3);
    EXPECT_NEAR(sc.force[1], sz.force[1], 1e-3);
  }
}

TEST(SimAerodynamics, WrapAngle) {
  EXPECT_NEAR(wrapAngle(3 * M_PI / 2), -M_PI / 2, 1e-15);
  EXPECT_NEAR(wrapAngle(-3 * M_PI / 2), M_PI / 2, 1e-15);
  EXPECT_NEAR(wrapAngle(-M_PI), M_PI, 1e-15);
  EXPECT_NEAR(wrapAngle(0.3), 0.3, 1e-16);
}

}  // namespace
}  // namespace tiltwing
