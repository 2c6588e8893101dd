#pragma once

// The values that flow between components each step, in SI units and the
// frame of the vehicle model (docs/vehicle-model.md): x right, y up, the pad's top at y = 0 with its centre
// at x = 0, tilt theta counter-clockwise positive. Positions and velocities
// are those of the body's bottom centre (the gimbal point).

#include <array>
#include <cstdint>

namespace hydestoc {

/// The true state of the vehicle at the start of a step.
struct VehicleState {
  std::int64_t step = 0;
  double t_s = 0.0;
  double x_m = 0.0;
  double y_m = 0.0;
  double vx_mps = 0.0;
  double vy_mps = 0.0;
  double theta_rad = 0.0;
  double omega_radps = 0.0;
  double propellant_kg = 0.0;
  double nozzle_rad = 0.0;  ///< actual nozzle angle relative to the body axis
  std::array<bool, 2> foot_contact{false, false};  ///< left (x < 0), right
  std::array<double, 2> foot_height_m{0.0, 0.0};   ///< left, right, above the surface
};

/// What guidance asks of the actuators (ranges of docs/vehicle-model.md).
struct ActuatorCommand {
  double fe = 0.0;       ///< main engine, [0, 1]; <= 0 is off
  double fs = 0.0;       ///< side thrusters, [-1, 1]; |fs| <= 0.5 is off
  double psi_rad = 0.0;  ///< nozzle angle relative to the body axis
};

/// An external disturbance force, applied at the vehicle's centre of mass.
struct WindForce {
  double fx_n = 0.0;
  double fy_n = 0.0;
};

}  // namespace hydestoc

namespace hydestoc {

/// What the sensor reports of a VehicleState: the same quantities with
/// noise and bias. Foot contacts and the propellant are reported as they are.
struct Measurement {
  std::int64_t step = 0;
  double x_m = 0.0;
  double y_m = 0.0;
  double vx_mps = 0.0;
  double vy_mps = 0.0;
  double theta_rad = 0.0;
  double omega_radps = 0.0;
  std::array<bool, 2> foot_contact{false, false};
  double propellant_kg = 0.0;  ///< the tank gauge, noise-free (no random draw)
};

/// A perfect measurement of `s`: the same quantities, no noise.
inline Measurement exact_measurement(const VehicleState& s) {
  Measurement m;
  m.step = s.step;
  m.x_m = s.x_m;
  m.y_m = s.y_m;
  m.vx_mps = s.vx_mps;
  m.vy_mps = s.vy_mps;
  m.theta_rad = s.theta_rad;
  m.omega_radps = s.omega_radps;
  m.foot_contact = s.foot_contact;
  m.propellant_kg = s.propellant_kg;
  return m;
}

}  // namespace hydestoc
