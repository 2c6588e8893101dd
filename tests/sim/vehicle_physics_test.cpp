// The vehicle model against analytic figures (docs/vehicle-model.md): free fall, hover,
// thrust, the rocket equation, side thrusters and the gimbal, propellant
// flow, and the ways a landing ends.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/actuators.h"
#include "sim/mass_properties.h"
#include "sim/planar.h"
#include "sim/vehicle_model.h"
#include "tests/test_support.h"

namespace hydestoc {
namespace {

using testing::calm_start;
using testing::drop;
using testing::shipped_vehicle;
using namespace planar;  // NOLINT: vector arithmetic

constexpr double kDeg = std::numbers::pi / 180.0;

class VehiclePhysics : public ::testing::Test {
 protected:
  VehicleConfig v = shipped_vehicle();
  double full_mass = vehicle_mass_properties(v, v.propellant_kg).mass_kg;
  double max_thrust =
      (v.main_throttle_offset + v.main_throttle_gain) * v.main_thrust_per_throttle_n;
  double max_flow = (v.main_throttle_offset + v.main_throttle_gain) * v.main_flow_kgps_per_throttle;

  VehicleInputs full_throttle() const {
    VehicleInputs in;
    in.main_thrust_n = max_thrust;
    in.flow_kgps = max_flow;
    return in;
  }
  /// At rest, tilted, with the lower foot `feet_m` above the pad.
  Scenario tilted_start(double theta_rad, double feet_m) const {
    ScenarioSet set = testing::shipped_scenarios().set("calm");
    set.theta_rad = {theta_rad, theta_rad};
    set.feet_height_m = feet_m;
    return draw_scenario(set, v, 1, 0);
  }
  static RigidPose at_height(double y) {
    RigidPose p;
    p.y_m = y;
    return p;
  }
  /// The first step's acceleration under `command` from rest at 10 m with
  /// full tanks, the nozzle centred and no actuator noise.
  RigidAcceleration start_acceleration(const ActuatorCommand& command) const {
    VehicleModel model(v);
    model.reset(at_height(10.0), v.propellant_kg);
    double nozzle = 0.0;
    const VehicleInputs in = actuator_inputs(v, command, ActuatorNoise{}, nozzle);
    return model.advance_to(v.step_s, in).start_acceleration;
  }
};

TEST_F(VehiclePhysics, WholeVehicleMassPropertiesMatchTheReferenceFigures) {
  const MassProperties2d m = vehicle_mass_properties(v, v.propellant_kg);
  EXPECT_NEAR(m.mass_kg, 30.58, 0.01);
  EXPECT_NEAR(m.com_height_m, 3.13, 0.01);
  EXPECT_NEAR(m.inertia_kgm2, 188.0, 0.5);
  const MassProperties2d dry = vehicle_mass_properties(v, 0.0);
  EXPECT_NEAR(dry.mass_kg, 30.582 - v.propellant_kg, 1e-9);
  EXPECT_LT(dry.inertia_kgm2, m.inertia_kgm2);
}

TEST_F(VehiclePhysics, FreeFallTouchesDownAtTheAnalyticSpeed) {
  const double h = 20.0;  // the calm start: feet 20 m above the pad
  RigidPose pose = at_height(h - v.leg_foot_m[1]);
  const EpisodeResult r = drop(calm_start(pose), v);
  ASSERT_TRUE(r.touched_down);
  const double expected = std::sqrt(2.0 * v.gravity_mps2 * h);
  EXPECT_NEAR(-r.td_vy_mps, expected, 0.005 * expected);
  EXPECT_EQ(r.outcome, Outcome::kCrashed);  // 19.8 m/s breaks the legs
}

TEST_F(VehiclePhysics, MassCorrectedHoverHoldsAltitudeForFiveSeconds) {
  VehicleModel model(v);
  model.reset(at_height(10.0), v.propellant_kg);
  for (int k = 1; k <= 300; ++k) {
    VehicleInputs in;
    in.main_thrust_n = vehicle_mass_properties(v, model.propellant_kg()).mass_kg * v.gravity_mps2;
    in.flow_kgps = in.main_thrust_n / v.main_thrust_per_throttle_n * v.main_flow_kgps_per_throttle;
    model.advance_to(k * v.step_s, in);
  }
  EXPECT_NEAR(model.pose().y_m, 10.0, 0.1);
  EXPECT_LT(model.propellant_kg(), v.propellant_kg - 1.0);  // it really burned
}

TEST_F(VehiclePhysics, FullThrottleAcceleratesAtThrustOverMassLessGravity) {
  VehicleModel model(v);
  model.reset(at_height(10.0), v.propellant_kg);
  const VehicleModel::Advance a = model.advance_to(v.step_s, full_throttle());
  const double expected = max_thrust / full_mass - v.gravity_mps2;
  EXPECT_NEAR(a.start_acceleration.ay_mps2, expected, 0.01 * expected);
  EXPECT_NEAR(model.pose().vy_mps / v.step_s, expected, 0.01 * expected);
}

TEST_F(VehiclePhysics, LongVerticalBurnMatchesTheRocketEquation) {
  VehicleModel model(v);
  model.reset(at_height(1000.0), v.propellant_kg);
  const int steps = 480;  // 8 s, 4.3 kg of the 5.04 kg
  for (int k = 1; k <= steps; ++k)
    model.advance_to(k * v.step_s, full_throttle());
  const double t = steps * v.step_s;
  const double m1 = full_mass - max_flow * t;
  const double expected = max_thrust / max_flow * std::log(full_mass / m1) - v.gravity_mps2 * t;
  EXPECT_NEAR(model.pose().vy_mps, expected, 0.005 * std::abs(expected));
  // With a constant mass the same burn would fall short by far more than that.
  const double constant_mass = (max_thrust / full_mass - v.gravity_mps2) * t;
  EXPECT_GT(expected - constant_mass, 0.05 * expected);
}

TEST_F(VehiclePhysics, SideThrusterPushesTowardItsSignAndTurnsTheBodyClockwise) {
  const MassProperties2d m = vehicle_mass_properties(v, v.propellant_kg);
  const RigidAcceleration a = start_acceleration(ActuatorCommand{0.0, 1.0, 0.0});
  const double force = v.side_force_per_power_n;
  // Centre-of-mass acceleration: the bottom's plus alpha x r_com (at rest).
  const double com_ax = a.ax_mps2 - a.alpha_radps2 * m.com_height_m;
  EXPECT_NEAR(com_ax, force / m.mass_kg, 0.01 * force / m.mass_kg);
  const double alpha = -(v.side_height_m - m.com_height_m) * force / m.inertia_kgm2;
  EXPECT_NEAR(a.alpha_radps2, alpha, 0.01 * std::abs(alpha));
  EXPECT_LT(a.alpha_radps2, 0.0);
}

TEST_F(VehiclePhysics, GimballedBurnPushesAgainstTheNozzleAngleAndTurnsClockwise) {
  const MassProperties2d m = vehicle_mass_properties(v, v.propellant_kg);
  const RigidAcceleration a = start_acceleration(ActuatorCommand{1.0, 0.0, 10.0 * kDeg});
  const double fx = -max_thrust * std::sin(10.0 * kDeg);
  const double com_ax = a.ax_mps2 - a.alpha_radps2 * m.com_height_m;
  EXPECT_NEAR(com_ax, fx / m.mass_kg, 0.01 * std::abs(fx / m.mass_kg));
  const double alpha = m.com_height_m * fx / m.inertia_kgm2;  // r = (0, -h) from the COM
  EXPECT_NEAR(a.alpha_radps2, alpha, 0.01 * std::abs(alpha));
  EXPECT_LT(com_ax, 0.0);
  EXPECT_LT(a.alpha_radps2, 0.0);
}

TEST_F(VehiclePhysics, PropellantFallsAtTheDocumentedRateAndEveryEngineStopsAtZero) {
  VehicleModel model(v);
  model.reset(at_height(1000.0), v.propellant_kg);
  double nozzle = 0.0;
  VehicleInputs in = actuator_inputs(v, ActuatorCommand{1.0, 1.0, 0.0}, ActuatorNoise{}, nozzle);
  const double flow = 0.9 * 0.6 + 0.018 * 1.0;  // the actuator table: 0.9 p + 0.018 s
  EXPECT_DOUBLE_EQ(in.flow_kgps, flow);
  model.advance_to(1.0, in);
  EXPECT_NEAR(v.propellant_kg - model.propellant_kg(), flow * 1.0, 1e-9);
  // Burn the rest; past the empty instant nothing pushes.
  const int empty_step = static_cast<int>(std::ceil(v.propellant_kg / flow / v.step_s));
  for (int k = 61; k <= empty_step + 30; ++k)
    model.advance_to(k * v.step_s, in);
  EXPECT_EQ(model.propellant_kg(), 0.0);
  // The side thruster spun the vehicle up; now its centre of mass falls
  // freely and nothing turns it.
  const RigidPose p = model.pose();
  const VehicleModel::Advance dry = model.advance_to((empty_step + 31) * v.step_s, in);
  EXPECT_EQ(dry.burn_s, 0.0);
  const RigidAcceleration& a = dry.start_acceleration;
  const planar::Vec2 r =
      planar::rotate(p.theta_rad, {0.0, vehicle_mass_properties(v, 0.0).com_height_m});
  const planar::Vec2 com = Vec2{a.ax_mps2, a.ay_mps2} + planar::spin(a.alpha_radps2, r) -
                           (p.omega_radps * p.omega_radps) * r;
  EXPECT_NEAR(com[0], 0.0, 1e-6);
  EXPECT_NEAR(com[1], -v.gravity_mps2, 1e-6);
  EXPECT_NEAR(a.alpha_radps2, 0.0, 1e-9);
}

TEST_F(VehiclePhysics, ShortVerticalDropSettlesOnTheFeetAtRest) {
  const EpisodeResult r = drop(calm_start(at_height(0.3 - v.leg_foot_m[1])), v);
  EXPECT_EQ(r.outcome, Outcome::kLanded) << r.reason;
  EXPECT_NEAR(r.miss_m, 0.0, 1e-6);
  EXPECT_NEAR(r.td_vy_mps, -std::sqrt(2.0 * v.gravity_mps2 * 0.3), 0.01);
}

TEST_F(VehiclePhysics, LandingTiltedPastTheTipOverAngleFallsOverAndIsACrash) {
  // Tip-over: the centre of mass passes over the lower foot at about 21 deg.
  const EpisodeResult r = drop(tilted_start(25.0 * kDeg, 0.05), v);
  EXPECT_EQ(r.outcome, Outcome::kCrashed) << r.reason;
  EXPECT_LT(-r.td_vy_mps, 1.5);  // a gentle touchdown: it is the tilt that fails
}

TEST_F(VehiclePhysics, TiltedAndSidewaysTouchdownsComeToRestWithinTwoSeconds) {
  // Touchdowns at 2 m/s down with up to 5 deg of tilt and 1 m/s sideways,
  // either way: the legs' damping brings the vehicle to rest (speed under
  // 0.1 m/s and rate under 2 deg/s, held 0.5 s) within 2 s of the first
  // contact, as a damped lander leg does, rather than rocking on one foot.
  for (const double tilt_deg : {-5.0, 0.0, 5.0}) {
    for (const double vx : {-1.0, 0.0, 1.0}) {
      Scenario s = tilted_start(tilt_deg * kDeg, 0.02);
      s.start.vx_mps = vx;
      s.start.vy_mps = -2.0;
      const EpisodeResult r = drop(s, v);
      const std::string what = fmt::format("tilt {} deg, vx {} m/s", tilt_deg, vx);
      ASSERT_EQ(r.outcome, Outcome::kLanded) << what << ": " << r.reason;
      ASSERT_TRUE(r.touched_down) << what;
      // 2 m/s, and 2 cm of fall to the first contact
      EXPECT_NEAR(r.td_vy_mps, -std::sqrt(4.0 + 2.0 * v.gravity_mps2 * 0.02), 0.01) << what;
      EXPECT_LE(r.time_s - r.td_time_s, 2.0) << what;
    }
  }
}

TEST_F(VehiclePhysics, LandingTiltedInsideTheTipOverAngleRightsItself) {
  const EpisodeResult r = drop(tilted_start(12.0 * kDeg, 0.05), v);
  EXPECT_EQ(r.outcome, Outcome::kLanded) << r.reason;
}

TEST_F(VehiclePhysics, LandingWithAFootOffThePadIsLandedOffPad) {
  RigidPose pose = at_height(0.3 - v.leg_foot_m[1]);
  pose.x_m = 4.5;  // the right foot at 5.93 m, past the pad's 4.95 m
  const EpisodeResult r = drop(calm_start(pose), v);
  EXPECT_EQ(r.outcome, Outcome::kLandedOffPad) << r.reason;
}

TEST_F(VehiclePhysics, FastTouchdownIsACrash) {
  RigidPose pose = at_height(0.5 - v.leg_foot_m[1]);
  pose.vy_mps = -6.0;
  const EpisodeResult r = drop(calm_start(pose), v);
  EXPECT_EQ(r.outcome, Outcome::kCrashed);
  EXPECT_GT(-r.td_vy_mps, v.max_touchdown_vy_mps);
}

TEST_F(VehiclePhysics, SameInputsGiveTheSameBitsAfterAnyHistory) {
  VehicleModel model(v);
  auto run = [&] {
    model.reset(at_height(10.0), v.propellant_kg);
    double nozzle = 0.0;
    for (int k = 1; k <= 200; ++k) {
      model.advance_to(k * v.step_s, actuator_inputs(v, ActuatorCommand{0.3, 0.7, 0.05},
                                                     ActuatorNoise{}, nozzle));
    }
    return model.pose();
  };
  const RigidPose a = run();
  // A different history in between: a landing, with the fine ground steps.
  model.reset(at_height(0.3 - v.leg_foot_m[1]), v.propellant_kg);
  for (int k = 1; k <= 120; ++k)
    model.advance_to(k * v.step_s, VehicleInputs{});
  const RigidPose b = run();
  EXPECT_EQ(a.x_m, b.x_m);
  EXPECT_EQ(a.y_m, b.y_m);
  EXPECT_EQ(a.theta_rad, b.theta_rad);
  EXPECT_EQ(a.omega_radps, b.omega_radps);
}

}  // namespace
}  // namespace hydestoc
