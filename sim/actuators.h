#pragma once

// The actuator table (docs/vehicle-model.md): from commands to forces and flow.
//   main engine: fe <= 0 off; else throttle p = offset + gain*fe, thrust
//     p*T_max (times a noise factor), plus a lateral force (noise) of
//     U(lo, hi)*thrust perpendicular to the nozzle;
//   side thrusters: |fs| <= dead band off; else power s = clamp(|fs|, band, 1)
//     and force sign(fs)*s*F_side (times a noise factor);
//   nozzle: clamped to +-max relative to the body, optionally rate limited;
//   flow: p*flow_main + s*flow_side while the tank holds propellant.

#include "sim/base/rng.h"
#include "sim/signals.h"
#include "sim/vehicle_config.h"
#include "sim/vehicle_model.h"

namespace hydestoc {

/// The noise factors of one step; the identity when noise is off.
struct ActuatorNoise {
  double main_scale = 1.0;
  double main_lateral = 0.0;
  double side_scale = 1.0;
};

/// One step's draw of the reference noise profile.
ActuatorNoise draw_actuator_noise(const ActuatorNoiseConfig& profile, Rng& rng);

/// The main engine's throttle p for a command fe (0: off).
double main_throttle(const VehicleConfig& config, double fe);
/// The side thrusters' power s for a command fs (0 inside the dead band).
double side_power(const VehicleConfig& config, double fs);

/// Forces and flow for `command`; `nozzle_rad` is the nozzle's angle before
/// the step and is moved toward the command (at once, or rate limited).
VehicleInputs actuator_inputs(const VehicleConfig& config, const ActuatorCommand& command,
                              const ActuatorNoise& noise, double& nozzle_rad);

}  // namespace hydestoc
