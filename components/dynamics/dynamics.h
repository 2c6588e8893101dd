#pragma once

// The dynamics component: the Simbody vehicle, its actuators and the
// episode's end, stepped once per control step.
//
//   reset(Scenario)                      -> VehicleState_0
//   step(ActuatorCommand_k, WindForce_k) -> VehicleState_{k+1}
//
// Inputs: the arbiter's command (clamped again here; zeroed from the step
// after the first foot contact when the vehicle file says so) and the wind
// force at the centre of mass. Step 0 also carries the scenario's initial
// kick. Actuator noise, when the scenario has it, comes from the plan's
// stream for the dynamics (Scenario::streams). Output: the true state; done() and
// result() once the episode has ended.

#include <optional>

#include "sim/base/rng.h"
#include "sim/episode_monitor.h"
#include "sim/scenario.h"
#include "sim/signals.h"
#include "sim/vehicle_config.h"
#include "sim/vehicle_model.h"

namespace hydestoc {

/// Move-only (it owns the Simbody model).
class Dynamics {
 public:
  Dynamics(const VehicleConfig& vehicle, const EpisodeRules& rules);

  VehicleState reset(const Scenario& scenario);
  VehicleState step(const ActuatorCommand& command, const WindForce& wind);
  /// Ends the current episode as a rig fault (the rig lost a member).
  void abort_as_rig_fault(const std::string& reason);

  const VehicleState& state() const { return state_; }
  bool done() const { return monitor_.done(); }
  const EpisodeResult& result() const { return monitor_.result(); }
  const VehicleConfig& vehicle() const { return vehicle_; }

 private:
  VehicleState observe_state(std::int64_t step) const;
  StepReport report(const std::optional<Touchdown>& touchdown) const;
  std::optional<Touchdown> find_touchdown(const VehicleState& before,
                                          const RigidAcceleration& accel) const;

  VehicleConfig vehicle_;
  VehicleModel model_;
  EpisodeMonitor monitor_;
  Rng noise_rng_{0};
  bool actuator_noise_ = false;
  double kick_fx_n_ = 0.0, kick_fy_n_ = 0.0;
  double nozzle_rad_ = 0.0;
  double initial_propellant_kg_ = 0.0;
  VehicleState state_;
};

}  // namespace hydestoc
