#include "sim/actuators.h"

#include <algorithm>
#include <cmath>

namespace hydestoc {

ActuatorNoise draw_actuator_noise(const ActuatorNoiseConfig& p, Rng& rng) {
  ActuatorNoise n;
  n.main_scale = rng.uniform(p.main_scale[0], p.main_scale[1]);
  n.main_lateral = rng.uniform(p.main_lateral[0], p.main_lateral[1]);
  n.side_scale = rng.uniform(p.side_scale[0], p.side_scale[1]);
  return n;
}

double main_throttle(const VehicleConfig& c, double fe) {
  fe = std::clamp(fe, 0.0, 1.0);
  return fe > 0.0 ? c.main_throttle_offset + c.main_throttle_gain * fe : 0.0;
}

double side_power(const VehicleConfig& c, double fs) {
  fs = std::clamp(fs, -1.0, 1.0);
  return std::abs(fs) > c.side_dead_band ? std::abs(fs) : 0.0;
}

VehicleInputs actuator_inputs(const VehicleConfig& c, const ActuatorCommand& command,
                              const ActuatorNoise& noise, double& nozzle_rad) {
  VehicleInputs in;
  const double throttle = main_throttle(c, command.fe);
  in.main_thrust_n = throttle * c.main_thrust_per_throttle_n * noise.main_scale;
  in.main_lateral_n = noise.main_lateral * in.main_thrust_n;

  const double power = side_power(c, command.fs);
  in.side_force_n = std::copysign(power * c.side_force_per_power_n * noise.side_scale, command.fs);

  const double target =
      std::clamp(command.psi_rad, -c.nozzle_max_angle_rad, c.nozzle_max_angle_rad);
  if (c.nozzle_rate_limit_radps > 0.0) {
    const double max_move = c.nozzle_rate_limit_radps * c.step_s;
    nozzle_rad += std::clamp(target - nozzle_rad, -max_move, max_move);
  } else {
    nozzle_rad = target;
  }
  in.nozzle_rad = nozzle_rad;
  in.flow_kgps = throttle * c.main_flow_kgps_per_throttle + power * c.side_flow_kgps_per_power;
  return in;
}

}  // namespace hydestoc
