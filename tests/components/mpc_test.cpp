// The MPC guidance: its plan model predicts the simulated vehicle, and it
// lands (and refuses bad settings).

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>

#include "components/dynamics/dynamics.h"
#include "components/mpc/mpc_config.h"
#include "components/mpc/plan_model.h"
#include "sim/actuators.h"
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

}  // namespace
}  // namespace hydestoc
