// The side-thruster modulation: inside the dead band a command becomes
// full-power pulses whose mean is the command; beyond it the command passes;
// off, nothing changes. At the arbiter the flown and the commanded side
// command are both kept.

#include "components/arbiter/side_modulation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "components/arbiter/arbiter.h"
#include "sim/actuators.h"
#include "sim/base/input_error.h"
#include "tests/test_support.h"

namespace hydestoc {
namespace {

constexpr double kBand = 0.5;

TEST(SideModulation, PulsesInsideTheDeadBandAverageToTheCommand) {
  for (const double fs : {0.01, -0.03, 0.137, -0.25, 0.4999, 0.5, -0.5}) {
    SideThrusterModulator m(SideModulation::kSigmaDelta, kBand);
    const int n = 600;
    double sum = 0.0;
    for (int k = 0; k < n; ++k) {
      const double out = m.modulate(fs);
      ASSERT_TRUE(out == 0.0 || out == std::copysign(1.0, fs)) << fs << " gave " << out;
      sum += out;
    }
    // First-order sigma-delta: the running error stays within half a pulse.
    EXPECT_LE(std::abs(sum - n * fs), 0.5 + 1e-9) << fs;
  }
}

TEST(SideModulation, APulseFiresTheThrustersAndACommandBeyondTheBandPasses) {
  const VehicleConfig v = testing::shipped_vehicle();
  ASSERT_EQ(v.side_dead_band, kBand);
  SideThrusterModulator m(SideModulation::kSigmaDelta, v.side_dead_band);
  // 0.2 alone would never fire the thrusters; modulated it fires 1 step in 5.
  int fired = 0;
  for (int k = 0; k < 50; ++k)
    fired += side_power(v, m.modulate(0.2)) > 0.0 ? 1 : 0;
  EXPECT_EQ(fired, 10);
  EXPECT_EQ(side_power(v, 0.2), 0.0);
  for (const double fs : {0.51, -0.8, 1.0})
    EXPECT_EQ(m.modulate(fs), fs);
}

TEST(SideModulation, OffChangesNothingAndResetStartsAfresh) {
  SideThrusterModulator off(SideModulation::kOff, kBand);
  for (const double fs : {0.0, 0.2, -0.49, 0.7})
    EXPECT_EQ(off.modulate(fs), fs);

  // Two steps of 0.2 leave 0.4 in the sum: a third fires, after a reset it
  // does not.
  SideThrusterModulator carried(SideModulation::kSigmaDelta, kBand);
  SideThrusterModulator fresh(SideModulation::kSigmaDelta, kBand);
  for (SideThrusterModulator* m : {&carried, &fresh}) {
    EXPECT_EQ(m->modulate(0.2), 0.0);
    EXPECT_EQ(m->modulate(0.2), 0.0);
  }
  fresh.reset();
  EXPECT_EQ(carried.modulate(0.2), 1.0);
  EXPECT_EQ(fresh.modulate(0.2), 0.0);
}

TEST(SideModulation, NamesParseAndAnUnknownOneIsRefused) {
  EXPECT_EQ(parse_side_modulation("off", "--side-modulation"), SideModulation::kOff);
  EXPECT_EQ(parse_side_modulation("sigma-delta", "--side-modulation"), SideModulation::kSigmaDelta);
  try {
    parse_side_modulation("pwm", "--side-modulation");
    FAIL() << "accepted 'pwm'";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "--side-modulation: expected off or sigma-delta, got 'pwm'");
  }
}

TEST(SideModulation, TheArbiterFliesThePulsesAndKeepsTheCommand) {
  const VehicleConfig v = testing::shipped_vehicle();
  ArbiterSettings settings;
  settings.side_modulation = SideModulation::kSigmaDelta;
  Arbiter arbiter(settings, v);
  const GuidanceCommands pid{{kPidSource, ActuatorCommand{0.5, -0.25, 0.0}}};
  double flown = 0.0;
  for (int k = 0; k < 8; ++k) {
    const Selection s = arbiter.select(Measurement{}, pid);
    EXPECT_EQ(s.fs_commanded, -0.25);
    EXPECT_TRUE(s.command->fs == 0.0 || s.command->fs == -1.0) << s.command->fs;  // pulses
    flown += s.command->fs;
  }
  EXPECT_EQ(flown, -2.0);  // their mean is the command: 8 steps at -0.25
}

}  // namespace
}  // namespace hydestoc
