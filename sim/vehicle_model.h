#pragma once

// The vehicle on Simbody: one planar rigid body (the body with its rigid
// legs and the nozzle's mass) on a MobilizedBody::Planar (q = theta, x, y of
// the body's bottom centre), pushed by one custom force element that holds
// the whole physics of docs/vehicle-model.md: gravity, main thrust along the gimballed
// nozzle at the gimbal, side thrusters, an external force at the centre of
// mass, and compliant Hunt-Crossley contact with friction at the two feet.
//
// Falling mass. Simbody 3.7 keeps mass properties in the topology, so a body
// cannot lose propellant in the State. The force element therefore computes
// the Newton-Euler accelerations of the vehicle as it is now (mass, centre of
// mass and inertia of mass_properties.h at the propellant left) and applies
// to Simbody's constant nominal body the spatial force that gives its frame
// exactly those accelerations:
//   a_c = F/m,  alpha = tau_c/I,  a_B = a_c - alpha x r_c + w^2 r_c,
//   F_sim = m0 (a_B + alpha x r0 - w^2 r0),  tau_sim = I0 alpha (about r0).
// The propellant left is known in closed form within a control step (the
// commands, and so the flow, are constant over it), and the engines are cut
// at the exact instant the tank empties by splitting the step there.
//
// Commands live in a discrete state variable, not in C++ members, so that
// Simbody's caches and the integrator see every change.

#include <array>
#include <memory>

#include "sim/signals.h"
#include "sim/vehicle_config.h"

namespace hydestoc {

/// Forces held constant over (part of) one control step.
struct VehicleInputs {
  double main_thrust_n = 0.0;   ///< along the nozzle axis
  double main_lateral_n = 0.0;  ///< perpendicular to the nozzle axis
  double nozzle_rad = 0.0;      ///< relative to the body axis
  double side_force_n = 0.0;    ///< perpendicular to the body axis, > 0 toward +x when upright
  double flow_kgps = 0.0;       ///< propellant flow while these act
  double external_fx_n = 0.0;   ///< at the centre of mass
  double external_fy_n = 0.0;
};

/// Position and velocity of the body's bottom centre, tilt and its rate.
struct RigidPose {
  double x_m = 0.0, y_m = 0.0, theta_rad = 0.0;
  double vx_mps = 0.0, vy_mps = 0.0, omega_radps = 0.0;
};

/// Accelerations of the body's bottom centre and the tilt.
struct RigidAcceleration {
  double ax_mps2 = 0.0, ay_mps2 = 0.0, alpha_radps2 = 0.0;
};

/// Points of the vehicle that can touch the ground, in the body frame.
struct VehicleGeometry {
  std::array<std::array<double, 2>, 2> feet;     ///< left, right
  std::array<std::array<double, 2>, 4> corners;  ///< the body rectangle
};

/// Move-only: owns the Simbody system and its integrator.
class VehicleModel {
 public:
  explicit VehicleModel(const VehicleConfig& config);
  ~VehicleModel();
  VehicleModel(VehicleModel&&) noexcept;
  VehicleModel& operator=(VehicleModel&&) noexcept;

  /// Starts over at time 0 from `pose` with `propellant_kg` in the tank.
  void reset(const RigidPose& pose, double propellant_kg);
  struct Advance {
    double burn_s = 0.0;                   ///< how long the engines could burn
    RigidAcceleration start_acceleration;  ///< at the start, under `inputs`
  };
  /// Integrates to `t_end_s` with `inputs` held, cutting every engine at the
  /// instant the tank empties.
  Advance advance_to(double t_end_s, const VehicleInputs& inputs);

  double time_s() const;
  RigidPose pose() const;
  RigidAcceleration acceleration() const;
  double propellant_kg() const;
  /// A point given in the body frame, in the world.
  std::array<double, 2> to_world(const std::array<double, 2>& body_point) const;

  const VehicleGeometry& geometry() const;
  const VehicleConfig& config() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace hydestoc
