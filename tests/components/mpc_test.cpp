// The MPC guidance: its plan model predicts the simulated vehicle, and it
// lands (and refuses bad settings).

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "components/dynamics/dynamics.h"
#include "components/mpc/mpc_config.h"
#include "components/mpc/plan_model.h"
#include "components/rig/campaign.h"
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

CampaignOptions mpc_campaign() {
  CampaignOptions o;
  o.controller = "mpc";
  o.side_modulation = "sigma-delta";
  o.out = "unused";
  return o;
}

TEST(MpcGuidance, LandsFixedReferenceEpisodesSoftlyAndNearTheTarget) {
  // 20 fixed reference episodes (kick, gusts, actuator and sensor noise).
  // Measured with the shipped settings on 100 episodes of seed 5: 100
  // landed, miss 0.019 m, touchdown speed 0.32 m/s; the bars are far from
  // those, so another build's last bits cannot cross them. A warm start
  // that leads nowhere is solved again from the cold guess within the step:
  // without that, every episode's second step fell back (the first plan
  // stops at its cap), 200 of 200 on seed 5; with it, none did.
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

TEST(MpcGuidance, WithNoUsablePlanEveryStepFallsBackToPidAndFliesPidsEpisode) {
  // Validity bounds no plan can meet: the MPC sends no command, the arbiter
  // falls back to pid at every step until touchdown, and the episode is the
  // PID's own, bit for bit.
  const std::filesystem::path bad = ::testing::TempDir() + "/mpc_never.yaml";
  // (and a budget of one iteration, so that the test is quick)
  std::string text = read_file(shipped_config_dir() / "mpc.yaml");
  for (const auto& [from, to] : {std::pair{"max_miss_m: 1.0", "max_miss_m: 0.0"},
                                 {"max_speed_error_mps: 1.0", "max_speed_error_mps: 0.0"},
                                 {"max_iterations_cold: 50", "max_iterations_cold: 1"},
                                 {"max_iterations_warm: 15", "max_iterations_warm: 1"}}) {
    const std::size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, std::string(from).size(), to);
  }
  write_file_atomically(bad, text);
  CampaignOptions o = mpc_campaign();
  o.mpc_file = bad;
  LocalRig mpc(make_rig_setup(o));
  o.controller = "pid";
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
