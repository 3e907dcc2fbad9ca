// sim.csv as render/ reads it: round trip, strict validation with named errors, interpolation.
#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "render/flight_log.h"
#include "synthetic_flight.h"

namespace tiltwing {
namespace {

std::string errorOf(const std::string& text) {
  try {
    parseSimCsv(text, "sim.csv");
  } catch (const SimLogError& e) {
    return e.what();
  }
  return "";
}

std::string row(double t) {
  std::string r = std::to_string(t);
  for (int c = 1; c < 21; ++c) r += ",1";
  return r + "\n";
}

TEST(FlightLog, RoundTripsThroughCsv) {
  const FlightLog a = testing_flight::log(testing_flight::plan(5, 11), 20);
  const std::string path = ::testing::TempDir() + "sim_roundtrip.csv";
  writeSimCsv(a, path);
  const FlightLog b = readSimCsv(path);
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) {
    EXPECT_NEAR(a.iw[k], b.iw[k], 1e-9);
    EXPECT_NEAR(a.thrust[k], b.thrust[k], 1e-6);
    EXPECT_NEAR(a.gamma_hi[k], b.gamma_hi[k], 1e-9);
  }
}

TEST(FlightLog, AnglesAreDegreesInTheFile) {
  const std::string header = std::string(kSimCsvHeader) + "\n";
  const FlightLog l = parseSimCsv(header + row(0) + row(1), "sim.csv");
  EXPECT_NEAR(l.iw[0], M_PI / 180, 1e-12);   // iw_deg = 1
  EXPECT_DOUBLE_EQ(l.thrust[0], 1);         // T_N = 1
}

TEST(FlightLog, ErrorsNameFileLineAndColumn) {
  const std::string header = std::string(kSimCsvHeader) + "\n";
  EXPECT_NE(errorOf("t_s,x_m\n" + row(0)).find("sim.csv:1: header"), std::string::npos);
  EXPECT_NE(errorOf(header + row(0) + "1,2,x" + row(0).substr(3)).find("sim.csv:3"), std::string::npos);
  std::string bad = row(0);
  bad.replace(bad.find(",1"), 2, ",abc");
  EXPECT_NE(errorOf(header + bad + row(1)).find("'x_m' is not a number"), std::string::npos);
  EXPECT_NE(errorOf(header + row(1) + row(0)).find("t_s must increase"), std::string::npos);
  EXPECT_NE(errorOf(header + row(0)).find("at least 2 rows"), std::string::npos);
  EXPECT_NE(errorOf(header + "0,1\n" + row(1)).find("expected 21 columns"), std::string::npos);
  EXPECT_NE(errorOf(header + row(0).substr(0, row(0).size() - 1) + ",5\n" + row(1)).find("more than 21"),
            std::string::npos);
  EXPECT_THROW(readSimCsv("/nonexistent/sim.csv"), SimLogError);
}

TEST(FlightLog, SampleInterpolatesAndClamps) {
  const FlightLog l = testing_flight::log(testing_flight::plan(10, 11), 10);
  size_t hint = 0;
  const FlightSample mid = sampleFlight(l, 0.55, &hint);
  EXPECT_NEAR(mid.x, 0.5 * (l.x[5] + l.x[6]), 1e-9);
  EXPECT_EQ(hint, 5u);
  EXPECT_NEAR(sampleFlight(l, -3).x, l.x.front(), 1e-12);
  EXPECT_NEAR(sampleFlight(l, 99).x, l.x.back(), 1e-12);
  // a stale hint must not change the answer
  size_t stale = 90;
  EXPECT_NEAR(sampleFlight(l, 0.55, &stale).x, mid.x, 1e-12);
}

}  // namespace
}  // namespace tiltwing
