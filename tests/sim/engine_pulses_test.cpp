// The engine's pulses below its minimum: a throttle at or above the minimum
// flies as it is; below it, only off and the minimum fly, and their mean over
// the steps is the throttle wanted. The extended command maps fe in [-1, 1]
// onto the engine's affine throttle line, off at -1 and the minimum at 0.

#include "sim/engine_pulses.h"

#include <gtest/gtest.h>

#include "sim/actuators.h"
#include "tests/test_support.h"

namespace hydestoc {
namespace {

TEST(EnginePulseTrain, FliesAThrottleBelowTheMinimumAsOffAndMinimumStepsOfTheSameMean) {
  const VehicleConfig v = testing::shipped_vehicle();
  const double minimum = v.main_throttle_offset;
  for (const double wanted : {0.0, 0.05, 0.1, 0.5 * minimum, 0.29}) {
    EnginePulseTrain engine(v);
    double sum = 0.0;
    const int steps = 600;
    for (int i = 0; i < steps; ++i) {
      const double flown = engine.throttle(wanted);
      EXPECT_TRUE(flown == 0.0 || flown == minimum) << wanted << " flew " << flown;
      sum += flown;
    }
    // The running error stays within half a pulse: the mean within that over the steps.
    EXPECT_NEAR(sum / steps, wanted, 0.5 * minimum / steps) << wanted;
  }
  EnginePulseTrain engine(v);
  EXPECT_EQ(engine.throttle(0.7), 0.7);
  EXPECT_EQ(engine.throttle(minimum), minimum);
}

TEST(EnginePulseTrain, TheExtendedCommandRunsTheThrottleLineFromOffAtMinusOneToTheMinimumAtZero) {
  const VehicleConfig v = testing::shipped_vehicle();
  EnginePulseTrain engine(v);
  EXPECT_EQ(engine.extended_command(0.4), 0.4);  // above the minimum: as it is
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(main_throttle(v, engine.extended_command(-1.0)), 0.0);
    EXPECT_NEAR(main_throttle(v, engine.extended_command(0.0)), v.main_throttle_offset, 1e-6);
  }
  double mean = 0.0;
  for (int i = 0; i < 400; ++i)
    mean += main_throttle(v, engine.extended_command(-0.5)) / 400;
  EXPECT_NEAR(mean, v.main_throttle_offset - 0.5 * v.main_throttle_gain, 0.01);
  // A reset forgets the running error: the same train again.
  EnginePulseTrain a(v), b(v);
  a.extended_command(-0.3);
  a.reset();
  for (int i = 0; i < 10; ++i)
    EXPECT_EQ(a.extended_command(-0.3), b.extended_command(-0.3)) << i;
}

}  // namespace
}  // namespace hydestoc
