// The wake aerodynamics (9)-(12) and the exact elimination of T, against values computed by hand
// (an independent Python evaluation of the paper's formulas with Table I's numbers).
#include <cmath>

#include <gtest/gtest.h>

#include "planner/aerodynamics.h"

namespace tiltwing {
namespace {

constexpr double kDeg = M_PI / 180;

struct HandCase {
  double v, alpha_deg, thrust, ve, alpha_e_deg, lift, drag;
};

TEST(Aerodynamics, MatchesHandComputedValues) {
  const AircraftParams p;
  const HandCase cases[] = {
      {20, 10, 2000, 26.2384184824, 7.6060914571, 4769.7582324137, 206.4339512332},
      {0.5, 75, 5298, 27.6471743078, 1.0009393311, 2258.0622235760, 100.6731680052},
      {40, 2, 800, 41.4171684424, 1.9315397393, 6027.9659251246, 262.8009119371},
  };
  for (const auto& c : cases) {
    const WingForces w = wingForces(p, c.v, c.alpha_deg * kDeg, c.thrust);
    EXPECT_NEAR(w.ve, c.ve, 1e-8);
    EXPECT_NEAR(w.alpha_e / kDeg, c.alpha_e_deg, 1e-8);
    EXPECT_NEAR(w.lift, c.lift, 1e-6);
    EXPECT_NEAR(w.drag, c.drag, 1e-6);
  }
}

TEST(Aerodynamics, DerivedConstantsMatchNotes) {
  const AircraftParams p;
  EXPECT_NEAR(p.lambda(), 0.03636, 1e-5);   // docs/paper-notes.md: lambda = 0.03636
  EXPECT_NEAR(p.s_star(), 0.789, 5e-4);     // docs/paper-notes.md: S* = 0.789
  EXPECT_NEAR(p.kappa(), 0.0034423386, 1e-9);
}

TEST(Aerodynamics, ExactEliminationHoldsHoverAtInitialTrim) {
  // docs/paper-notes.md: the trim tau at alpha = 75 deg, V = 0.5 m/s is 1539.6 N; f then carries the weight
  const AircraftParams p;
  const double f = normalForce(p, 75 * kDeg, 0.25, 1539.6);
  EXPECT_NEAR(thrustFromTau(p, 1539.6, 75 * kDeg), 5299.804494, 1e-5);
  EXPECT_NEAR(f, 7377.97072, 1e-4);
  EXPECT_NEAR(f / (p.mass * p.gravity), 1.0, 2e-4);
}

TEST(Aerodynamics, TauAndThrustAreInverse) {
  const AircraftParams p;
  for (double a = -60; a <= 85; a += 5) {
    const double t = thrustFromTau(p, tauFromThrust(p, 4321.0, a * kDeg), a * kDeg);
    EXPECT_NEAR(t, 4321.0, 1e-9);
  }
}

TEST(Aerodynamics, PolesOfThrustMatchNotes) {
  // docs/paper-notes.md: the exact f has poles near alpha = 91.9 deg and -87.7 deg
  const AircraftParams p;
  double lo = 0, hi = 0;
  thrustPoles(p, &lo, &hi);
  EXPECT_NEAR(hi / kDeg, 91.9, 0.05);
  EXPECT_NEAR(lo / kDeg, -87.7, 0.05);
  EXPECT_NEAR(thrustDenominator(p, hi), 0, 1e-12);
  EXPECT_NEAR(thrustDenominator(p, lo), 0, 1e-12);
}

TEST(Aerodynamics, SlopeMatchesFiniteDifferenceOfDifferentStep) {
  const AircraftParams p;
  const double a = 40 * kDeg, e = 100, tau = 1200;
  const double h = 1e-4;
  const double fd = (normalForce(p, a + h, e, tau) - normalForce(p, a - h, e, tau)) / (2 * h);
  EXPECT_NEAR(normalForceSlope(p, a, e, tau), fd, 1e-3 * std::fabs(fd));
}

}  // namespace
}  // namespace tiltwing
