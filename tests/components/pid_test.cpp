// The reference PID: the loops of the study's table (docs/guidance.md), the integrator's
// clamp, reset, and silence with a foot down; the optional descent knee.

#include "components/pid/pid.h"

#include <gtest/gtest.h>

#include <cmath>

#include "components/campaign/campaign.h"
#include "components/rig/local_rig.h"
#include "sim/base/input_error.h"
#include "sim/feet_altitude.h"
#include "sim/normalised_state.h"
#include "tests/test_support.h"

namespace hydestoc {
namespace {

PidGains shipped_gains() {
  return load_pid_gains(shipped_config_dir() / "pid_gains.yaml");
}

/// 5 m up, 1 m off the pad, descending at 3 m/s, tilted and turning.
Measurement descending() {
  Measurement m;
  m.x_m = 1.0;
  m.y_m = 5.0;
  m.vx_mps = 0.5;
  m.vy_mps = -3.0;
  m.theta_rad = 0.05;
  m.omega_radps = -0.1;
  return m;
}

TEST(Pid, ReproducesTheReferenceLoopsOnOneState) {
  Pid pid(shipped_gains(), testing::shipped_vehicle().leg_foot_m);
  const Measurement m = descending();
  const NormalisedState s = normalise(m);
  const ActuatorCommand c = pid.command(m);
  // The study's table, by hand (first step: I = e).
  const double e_main = -0.1 - s.dy + 0.1 * s.dx;
  EXPECT_DOUBLE_EQ(c.fe,
                   (10.0 * e_main + 10.0 * (-s.vy + 0.1 * s.vx)) * (50.0 * std::abs(s.dx) + 1.0));
  EXPECT_DOUBLE_EQ(c.fs, -(5.0 * (-s.theta + 0.2 * s.dx) + 6.0 * (-s.omega + 0.2 * s.vx)));
  const double e_nozzle = s.theta - 0.06 * s.dx;  // |dx| > 0.01 and dy < 0.5
  EXPECT_DOUBLE_EQ(c.psi_rad,
                   0.085 * e_nozzle + 0.001 * e_nozzle + 10.55 * (s.omega - 0.06 * s.vx));
}

TEST(Pid, IntegratorIsClampedAndResetClearsIt) {
  PidGains gains = shipped_gains();
  gains.nozzle = PidLoopGains{0.0, 1.0, 0.0, 0.0};  // psi = I alone
  Pid pid(gains, testing::shipped_vehicle().leg_foot_m);
  Measurement m;
  m.y_m = 5.0;
  m.theta_rad = 0.5;
  for (int i = 0; i < 100; ++i)
    pid.command(m);
  EXPECT_DOUBLE_EQ(pid.command(m).psi_rad, gains.integral_limit);
  m.theta_rad = -0.5;  // unwinds at once from the clamp, not from 50
  EXPECT_DOUBLE_EQ(pid.command(m).psi_rad, gains.integral_limit - 0.5);
  pid.reset();
  EXPECT_DOUBLE_EQ(pid.command(m).psi_rad, -0.5);
}

TEST(Pid, EveryCommandIsZeroWithAFootDown) {
  Pid pid(shipped_gains(), testing::shipped_vehicle().leg_foot_m);
  Measurement m;
  m.x_m = 2.0;
  m.theta_rad = 0.2;
  m.foot_contact = {false, true};
  const ActuatorCommand c = pid.command(m);
  EXPECT_EQ(c.fe, 0.0);
  EXPECT_EQ(c.fs, 0.0);
  EXPECT_EQ(c.psi_rad, 0.0);
}

TEST(Pid, WrittenGainsReadBackToTheSameBits) {
  PidGains g = shipped_gains();
  g.side.kp = 7.123456789012345;
  g.nozzle.ki = 1e-7 / 3.0;
  const PidGains back =
      parse_pid_gains(ConfigNode::load_string(pid_gains_yaml(g, "fitted\nby a test"), "test"));
  EXPECT_EQ(back.side.kp, g.side.kp);
  EXPECT_EQ(back.nozzle.ki, g.nozzle.ki);
  EXPECT_EQ(back.main.kd, g.main.kd);
  EXPECT_EQ(back.main_x_gain, g.main_x_gain);
  EXPECT_EQ(back.nozzle_dy_max, g.nozzle_dy_max);
  EXPECT_EQ(back.integral_limit, g.integral_limit);
  EXPECT_FALSE(back.integrate_below_m);
  g.integrate_below_m = 8.0;
  const PidGains held = parse_pid_gains(ConfigNode::load_string(pid_gains_yaml(g, "held"), "test"));
  EXPECT_EQ(held.integrate_below_m, 8.0);
  EXPECT_FALSE(held.main_descent_knee);
  g.main_descent_knee = 1.0 / 3.0;
  const PidGains knee = parse_pid_gains(ConfigNode::load_string(pid_gains_yaml(g, "knee"), "test"));
  EXPECT_EQ(knee.main_descent_knee, g.main_descent_knee);
}

TEST(Pid, DescentKneeShapesTheMainLoopAboveItsTargetOnly) {
  PidGains gains = shipped_gains();
  gains.main_descent_knee = 0.5;
  Pid shaped(gains, testing::shipped_vehicle().leg_foot_m);
  Pid linear(shipped_gains(), testing::shipped_vehicle().leg_foot_m);
  Measurement m = descending();
  const NormalisedState s = normalise(m);
  const double e = -0.1 - s.dy + 0.1 * s.dx;  // above the target: e < 0
  ASSERT_LT(e, 0.0);
  const double shaped_e = -std::sqrt(0.5 * -e);
  EXPECT_DOUBLE_EQ(shaped.command(m).fe,
                   (10.0 * shaped_e + 10.0 * (-s.vy + 0.1 * s.vx)) * (50.0 * std::abs(s.dx) + 1.0));
  // Below the target (e > 0) the loop is the linear one; the other loops
  // never change.
  m.y_m = -3.0;
  shaped.reset();
  ASSERT_GT(-0.1 - normalise(m).dy + 0.1 * s.dx, 0.0);
  const ActuatorCommand below = shaped.command(m), reference = linear.command(m);
  EXPECT_EQ(below.fe, reference.fe);
  EXPECT_EQ(below.fs, reference.fs);
  EXPECT_EQ(below.psi_rad, reference.psi_rad);
  const std::string text = pid_gains_yaml(gains, "knee");
  for (const char* bad : {"descent_knee: 0", "descent_knee: -1"}) {
    std::string wrong = text;
    wrong.replace(wrong.find("descent_knee: 0.5"), 17, bad);
    EXPECT_THROW(parse_pid_gains(ConfigNode::load_string(wrong, "test")), InputError) << bad;
  }
}

TEST(Pid, DescentKneeLandsACalmStartThatTheLinearLoopHovers) {
  // The shipped HYDESTOC gains put the main loop's target at the touchdown
  // height, which only the square-root descent reaches in time: it brakes
  // at a constant rate where the linear loop slows in proportion to the
  // height. Flown alone from the calm start (no randomness) on the local
  // rig: with the knee a soft landing on about 1.8 kg (twice the 0.94 kg
  // optimum is 1.9), without it the linear loop hovers down until the tank
  // runs dry.
  CampaignOptions o;
  o.out = "unused";
  o.scenario = "calm";
  o.gains_file = shipped_config_dir() / "pid_gains_hydestoc.yaml";
  RigSetup with_knee = make_rig_setup(o);
  ASSERT_TRUE(with_knee.gains.main_descent_knee);
  RigSetup without = with_knee;
  without.gains.main_descent_knee.reset();
  const EpisodeResult a = LocalRig(with_knee).run_episode(1, 0).result;
  const EpisodeResult b = LocalRig(without).run_episode(1, 0).result;
  EXPECT_EQ(a.outcome, Outcome::kLanded);
  EXPECT_LT(a.fuel_kg, 2.2);
  EXPECT_LT(std::abs(a.td_vy_mps), 1.0);
  EXPECT_GT(b.fuel_kg, 2.0 * a.fuel_kg);
  EXPECT_GT(b.td_time_s, 2.0 * a.td_time_s);
}

TEST(Pid, IntegratorsHoldAboveIntegrateBelowM) {
  const VehicleConfig v = testing::shipped_vehicle();
  PidGains gains = load_pid_gains(shipped_config_dir() / "pid_gains_hydestoc.yaml");
  ASSERT_NE(gains.side.ki, 0.0);  // the fitted loops do integrate
  Measurement high, low;
  high.y_m = 15.0;
  high.x_m = low.x_m = 0.8;
  high.theta_rad = low.theta_rad = 0.03;
  low.y_m = 3.0;
  const auto after_a_climb = [&](std::optional<double> below) {
    gains.integrate_below_m = below;
    Pid pid(gains, v.leg_foot_m);
    for (int i = 0; i < 200; ++i)  // the upper source's flight
      pid.command(high);
    return pid.command(low);
  };
  const auto fresh = [&](std::optional<double> below) {
    gains.integrate_below_m = below;
    Pid pid(gains, v.leg_foot_m);
    return pid.command(low);
  };
  // Held above 8 m: at 3 m it commands what a PID that never flew high does.
  const ActuatorCommand held = after_a_climb(8.0), first = fresh(8.0);
  EXPECT_EQ(held.fe, first.fe);
  EXPECT_EQ(held.fs, first.fs);
  EXPECT_EQ(held.psi_rad, first.psi_rad);
  // Without it the sums wound up high and the side command differs.
  EXPECT_NE(after_a_climb(std::nullopt).fs, fresh(std::nullopt).fs);
  // The bound is the lower foot's height, the arbiter's.
  ASSERT_GT(feet_altitude_m(low, v.leg_foot_m), 0.0);
  EXPECT_NE(after_a_climb(feet_altitude_m(high, v.leg_foot_m)).fs, first.fs);
}

}  // namespace
}  // namespace hydestoc
