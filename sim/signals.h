#pragma once

// The values that flow between components each step, in SI units and the
// frame of the vehicle model (docs/vehicle-model.md): x right, y up, the
// pad's top at y = 0 with its centre at x = 0, tilt theta counter-clockwise
// positive. Positions and velocities
// are those of the body's bottom centre (the gimbal point).

#include <array>
#include <cstdint>

namespace hydestoc {

/// The quantities a sensor reports of the vehicle, and part of its true
/// state: the step, the body bottom's position and velocity, tilt and rate,
/// the foot contacts and the tank gauge. Written once, for VehicleState and
/// Measurement alike (and for their messages, components/bus/convert.cpp).
struct ObservedQuantities {
  std::int64_t step = 0;
  double x_m = 0.0;
  double y_m = 0.0;
  double vx_mps = 0.0;
  double vy_mps = 0.0;
  double theta_rad = 0.0;
  double omega_radps = 0.0;
  std::array<bool, 2> foot_contact{false, false};  ///< left (x < 0), right
  double propellant_kg = 0.0;  ///< in a Measurement the tank gauge, noise-free (no random draw)
};

/// The true state of the vehicle at the start of a step.
struct VehicleState : ObservedQuantities {
  double t_s = 0.0;
  double nozzle_rad = 0.0;                        ///< actual nozzle angle relative to the body axis
  std::array<double, 2> foot_height_m{0.0, 0.0};  ///< left, right, above the surface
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

/// What the sensor reports of a VehicleState: the same quantities with
/// noise and bias. Foot contacts and the propellant are reported as they are.
struct Measurement : ObservedQuantities {};

/// A perfect measurement of `s`: the same quantities, no noise.
inline Measurement exact_measurement(const VehicleState& s) {
  return Measurement{static_cast<const ObservedQuantities&>(s)};
}

}  // namespace hydestoc
