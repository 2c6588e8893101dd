// Sensor and wind: seeded, reproducible, and the statistics they promise.

#include <gtest/gtest.h>

#include <array>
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

TEST(Wind, EpsilonGreedyWindBlowsOnlyWhileAirborneUnlessMarkedOnGround) {
  const ScenarioFile file = testing::shipped_scenarios();
  Wind airborne_only, on_ground;
  airborne_only.reset(file.wind("gusts_eps50"), 5);
  on_ground.reset(file.wind("gusts_eps50_ground"), 5);
  VehicleState s;
  s.foot_contact = {false, true};  // one foot down: on the ground
  for (int k = 0; k < 2000; ++k) {
    s.step = k;
    const WindForce f = airborne_only.force(s);
    EXPECT_EQ(f.fx_n, 0.0);
    EXPECT_EQ(f.fy_n, 0.0);
    EXPECT_GE(std::abs(on_ground.force(s).fx_n), 40.0);
  }
  // Airborne again, both blow the same wind: the re-draws went on meanwhile.
  s.foot_contact = {false, false};
  s.step = 2000;
  const WindForce a = airborne_only.force(s);
  EXPECT_GE(std::abs(a.fx_n), 40.0);
  EXPECT_EQ(a.fx_n, on_ground.force(s).fx_n);
}

TEST(Wind, RandomDirectionWindKeepsItsMagnitudeAndCoversEveryDirection) {
  // The shipped random-direction wind without its gusts.
  WindSpec spec = testing::shipped_scenarios().wind("gusts_eps50_dir");
  std::erase_if(spec.components, [](const WindComponentSpec& part) {
    return part.model != WindComponentSpec::Model::kEpsilonGreedy;
  });
  ASSERT_EQ(spec.components.size(), 1u);
  Wind wind;
  wind.reset(spec, 9);
  VehicleState s;
  std::array<int, 4> quadrant{};  // of the wind's angle
  const int n = 20000;
  for (int k = 0; k < n; ++k) {
    s.step = k;
    const WindForce f = wind.force(s);
    const double magnitude = std::hypot(f.fx_n, f.fy_n);
    EXPECT_GE(magnitude, 40.0 - 1e-9);
    EXPECT_LE(magnitude, 60.0 + 1e-9);
    quadrant[(f.fx_n < 0.0 ? 1 : 0) + (f.fy_n < 0.0 ? 2 : 0)]++;
  }
  // About 1000 re-draws at epsilon 0.05: each quadrant holds the wind for
  // about a quarter of the steps.
  for (int q : quadrant)
    EXPECT_NEAR(q, n / 4, n / 10);
}

}  // namespace
}  // namespace hydestoc
