// Sensor and wind: seeded, reproducible, and the statistics they promise.

#include <gtest/gtest.h>

#include <cmath>

#include "components/sensor/sensor.h"
#include "components/wind/wind.h"
#include "tests/test_support.h"

namespace hydestoc {
namespace {

TEST(Sensor, NoiseHasTheConfiguredSpreadAndBiasAndRepeatsForASeed) {
  SensorSpec spec;
  spec.sigma = {0.01, 0.0, 0.0, 0.0, 0.0, 0.0};
  spec.bias = {0.0, 0.5, 0.0, 0.0, 0.0, 0.0};
  Sensor a, b;
  a.reset(spec, 42);
  b.reset(spec, 42);
  VehicleState truth;
  truth.x_m = 1.0;
  double sum = 0.0, sq = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Measurement ma = a.measure(truth);
    ASSERT_EQ(ma.x_m, b.measure(truth).x_m);
    EXPECT_EQ(ma.y_m, 0.5);
    sum += ma.x_m - 1.0;
    sq += (ma.x_m - 1.0) * (ma.x_m - 1.0);
  }
  EXPECT_NEAR(sum / n, 0.0, 4.0 * 0.01 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sq / n), 0.01, 0.0003);
}

TEST(Wind, EpsilonGreedyHoldsFiftyNewtonsAndRedrawsAtRateEpsilon) {
  const ScenarioFile file = testing::shipped_scenarios();
  Wind wind;
  wind.reset(file.wind("eps50"), 7);
  VehicleState s;
  double last = 0.0;
  int changes = 0;
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    s.step = k;
    const WindForce f = wind.force(s);
    EXPECT_GE(std::abs(f.fx_n), 40.0);
    EXPECT_LE(std::abs(f.fx_n), 60.0);
    EXPECT_EQ(f.fy_n, 0.0);
    if (k > 0 && f.fx_n != last)
      ++changes;
    last = f.fx_n;
  }
  EXPECT_NEAR(static_cast<double>(changes) / n, 0.05, 0.006);
}

TEST(Wind, GustsBlowOnlyWhileAirborne) {
  const ScenarioFile file = testing::shipped_scenarios();
  Wind wind;
  wind.reset(file.wind("gusts"), 3);
  VehicleState s;
  s.foot_contact = {true, false};
  for (int k = 0; k < 5000; ++k) {
    const WindForce f = wind.force(s);
    EXPECT_EQ(f.fx_n, 0.0);
    EXPECT_EQ(f.fy_n, 0.0);
  }
  s.foot_contact = {false, false};
  int gusts = 0;
  for (int k = 0; k < 20000; ++k) {
    const WindForce f = wind.force(s);
    if (f.fx_n != 0.0)
      ++gusts;
    EXPECT_LE(f.fy_n, 0.0);
  }
  EXPECT_NEAR(gusts / 20000.0, 0.005, 0.0015);
}

}  // namespace
}  // namespace hydestoc
