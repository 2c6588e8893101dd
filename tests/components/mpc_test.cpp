// The MPC guidance: its plan model predicts the simulated vehicle, and it
// lands (and refuses bad settings).

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "components/campaign/campaign.h"
#include "components/dynamics/dynamics.h"
#include "components/mpc/disturbance_estimate.h"
#include "components/mpc/mpc_config.h"
#include "components/mpc/mpc_guidance.h"
#include "components/mpc/plan_model.h"
#include "sim/actuators.h"
#include "sim/base/staged_dir.h"
#include "tests/test_support.h"

namespace hydestoc {
namespace {

// A second of flight under fixed commands, in calm air with no noise: the
// plan model's rollout against the Simbody vehicle.
TEST(MpcPlanModel, PredictsTheSimulatedVehicleOverASecondOfPoweredFlight) {
  const VehicleConfig v = testing::shipped_vehicle();
  RigidPose pose;
  pose.y_m = 15.0;
  pose.vy_mps = -8.0;
  pose.vx_mps = 1.0;
  for (const ActuatorCommand command :
       {ActuatorCommand{0.5, 0.0, 0.0}, ActuatorCommand{0.5, 0.0, 0.1},
        ActuatorCommand{0.5, 0.8, 0.0}, ActuatorCommand{0.8, -0.9, -0.15}}) {
    Dynamics dynamics(v, testing::shipped_scenarios().rules);
    VehicleState s = dynamics.reset(testing::calm_start(pose));
    const PlanModel model = plan_model(v, s.propellant_kg);
    PlanState<double> plan = plan_state(model, exact_measurement(s));
    const PlanControl<double> control{main_throttle(v, command.fe),
                                      std::copysign(side_power(v, command.fs), command.fs),
                                      command.psi_rad};
    for (int k = 0; k < 60; ++k) {
      s = dynamics.step(command, WindForce{});
      plan = plan_step(model, plan, control, v.step_s);
    }
    const PlanState<double> b = bottom_pose(model, plan);
    const std::string trace =
        fmt::format("fe {} fs {} psi {}", command.fe, command.fs, command.psi_rad);
    EXPECT_NEAR(b.x, s.x_m, 0.05) << trace;
    EXPECT_NEAR(b.y, s.y_m, 0.05) << trace;
    EXPECT_NEAR(b.vx, s.vx_mps, 0.1) << trace;
    EXPECT_NEAR(b.vy, s.vy_mps, 0.15) << trace;  // the plan holds the mass: 1.3 % more
    EXPECT_NEAR(b.theta, s.theta_rad, 0.01) << trace;
    EXPECT_NEAR(b.omega, s.omega_radps, 0.02) << trace;
  }
}

TEST(MpcDisturbanceEstimate, ConvergesToTheResidualsRmsAndForgetsItOverItsMemory) {
  DisturbanceEstimate e(1.0, 1.0 / 60.0);
  EXPECT_EQ(e.rms_mps2(), 0.0);
  for (int k = 0; k < 600; ++k)  // ten memories of +-3 m/s^2
    e.observe(k % 2 == 0 ? 3.0 : -3.0);
  EXPECT_NEAR(e.rms_mps2(), 3.0, 1e-3);
  for (int k = 0; k < 60; ++k)  // one memory of nothing: the mean square falls by e
    e.observe(0.0);
  EXPECT_NEAR(e.rms_mps2(), 3.0 * std::exp(-0.5), 0.02);
  e.reset();
  EXPECT_EQ(e.rms_mps2(), 0.0);
}

// `mpc` flown on the Simbody vehicle from rest 20 m up (after a reset), in
// calm air with no noise, or with a vertical force the plan model does not
// know (+-100 N, alternating each step); the descent envelope's weight at
// each step until a foot touches.
std::vector<double> envelope_weights(MpcGuidance& mpc, bool shaken) {
  const VehicleConfig v = testing::shipped_vehicle();
  Dynamics dynamics(v, testing::shipped_scenarios().rules);
  RigidPose pose;
  pose.y_m = 20.0;
  VehicleState s = dynamics.reset(testing::calm_start(pose));
  mpc.reset();
  std::vector<double> weights;
  while (!s.foot_contact[0] && !s.foot_contact[1] && weights.size() < 600) {
    const std::optional<ActuatorCommand> command = mpc.command(exact_measurement(s));
    if (!command)
      break;
    weights.push_back(mpc.last_solve().envelope_weight);
    const double push = shaken ? (weights.size() % 2 == 0 ? 100.0 : -100.0) : 0.0;
    s = dynamics.step(*command, WindForce{0.0, push});
  }
  return weights;
}

TEST(MpcGuidance, KeepsItsDescentEnvelopeInProportionToTheDisturbanceItMeasures) {
  // Shaken (3.3 m/s^2 rms unexplained): fully on from the first second to
  // the ground. Then, reset, calm: the plan model explains the motion (it
  // leaves at most 0.0017 m/s^2 rms, measured), so the envelope stays off
  // and the plan brakes late and hard; nothing of the shaken episode is
  // remembered.
  MpcGuidance mpc(load_mpc_config(shipped_config_dir() / "mpc.yaml"), testing::shipped_vehicle());
  const std::vector<double> shaken = envelope_weights(mpc, true);
  ASSERT_GT(shaken.size(), 120u);
  EXPECT_EQ(*std::min_element(shaken.begin() + 60, shaken.end()), 1.0);
  const std::vector<double> calm = envelope_weights(mpc, false);
  ASSERT_GT(calm.size(), 120u);
  EXPECT_LT(*std::max_element(calm.begin(), calm.end()), 0.1);
}

CampaignOptions mpc_campaign() {
  CampaignOptions o;
  o.rule = "mpc";
  o.side_modulation = "sigma-delta";
  o.out = "unused";
  return o;
}

TEST(MpcGuidance, LandsFixedReferenceEpisodesSoftlyAndNearTheTarget) {
  // 20 fixed reference episodes (kick, gusts, actuator and sensor noise).
  // Measured with the shipped settings on 200 episodes of seed 5: 200
  // landed, miss 0.017 m, touchdown speed 0.33 m/s (of vx and vy); the bars
  // are far from those, so another build's last bits cannot cross them. A
  // warm start that leads nowhere is solved again from the cold guess within
  // the step: without that, every episode's second step fell back (the
  // first plan stops at its cap), 200 of 200 on seed 5; with it, none did.
  LocalRig rig(make_rig_setup(mpc_campaign()));
  int landed = 0, fell_back = 0;
  double miss = 0.0, speed = 0.0;
  for (std::uint64_t i = 0; i < 20; ++i) {
    const EpisodeRecord record = rig.run_episode(7, i);
    const EpisodeResult& r = record.result;
    fell_back += record.fallbacks > 0 ? 1 : 0;
    landed += r.outcome == Outcome::kLanded ? 1 : 0;
    miss += r.miss_m / 20.0;
    speed += std::hypot(r.td_vx_mps, r.td_vy_mps) / 20.0;
  }
  EXPECT_GE(landed, 18);
  EXPECT_LT(miss, 0.3);
  EXPECT_LT(speed, 1.0);
  EXPECT_LE(fell_back, 4);
}

// The shipped settings with `from` replaced by `to` (each must be there), in a
// temporary file.
std::filesystem::path mpc_settings_with(
    const std::string& name, std::initializer_list<std::pair<const char*, const char*>> changes) {
  const std::filesystem::path file = ::testing::TempDir() + "/" + name;
  std::string text = read_file(shipped_config_dir() / "mpc.yaml");
  for (const auto& [from, to] : changes) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos)
      text.replace(at, std::string(from).size(), to);
  }
  write_file_atomically(file, text);
  return file;
}

TEST(MpcGuidance, FliesACalmStartWithin30PercentOfThePropellantOptimum) {
  // From rest 20 m up (the calm set: no noise, no kick, no gust) the
  // optimum, free fall then full thrust, burns 0.94 kg. With the envelope
  // kept whatever the disturbance it brakes early for noise that never
  // comes. Measured: 1.08 kg, against 1.64 kg with the envelope always on.
  CampaignOptions o = mpc_campaign();
  o.scenario = "calm";
  const EpisodeRecord relaxed = LocalRig(make_rig_setup(o)).run_episode(1, 0);
  o.settings_files["mpc"] = mpc_settings_with(
      "mpc_envelope_always.yaml", {{"envelope_full_at_mps2: ", "envelope_full_at_mps2: 0 #"}});
  const EpisodeRecord always = LocalRig(make_rig_setup(o)).run_episode(1, 0);
  ASSERT_EQ(relaxed.result.outcome, Outcome::kLanded);
  ASSERT_EQ(always.result.outcome, Outcome::kLanded);
  EXPECT_LT(relaxed.result.fuel_kg, 1.3 * 0.94);
  EXPECT_GT(always.result.fuel_kg - relaxed.result.fuel_kg, 0.1);
}

TEST(MpcGuidance, WithNoUsablePlanEveryStepFallsBackToPidAndFliesPidsEpisode) {
  // Validity bounds no plan can meet: the MPC sends no command, the arbiter
  // falls back to pid at every step until touchdown, and the episode is the
  // PID's own, bit for bit.
  // (and a budget of one iteration, so that the test is quick)
  CampaignOptions o = mpc_campaign();
  o.settings_files["mpc"] =
      mpc_settings_with("mpc_never.yaml", {{"max_miss_m: 1.0", "max_miss_m: 0.0"},
                                           {"max_speed_error_mps: 1.0", "max_speed_error_mps: 0.0"},
                                           {"max_iterations_cold: 50", "max_iterations_cold: 1"},
                                           {"max_iterations_warm: 15", "max_iterations_warm: 1"}});
  LocalRig mpc(make_rig_setup(o));
  o.rule = "pid";
  LocalRig pid(make_rig_setup(o));
  for (std::uint64_t i = 0; i < 3; ++i) {
    const EpisodeRecord a = mpc.run_episode(7, i);
    const EpisodeRecord b = pid.run_episode(7, i);
    EXPECT_EQ(a.result.miss_m, b.result.miss_m) << i;
    EXPECT_EQ(a.result.td_vy_mps, b.result.td_vy_mps) << i;
    EXPECT_EQ(a.final_state.x_m, b.final_state.x_m) << i;
    // Every step in flight fell back (the touchdown step may count either way).
    const double flight_steps = a.result.td_time_s / testing::shipped_vehicle().step_s;
    EXPECT_NEAR(static_cast<double>(a.fallbacks), flight_steps, 1.0) << i;
  }
}

}  // namespace
}  // namespace hydestoc
