#pragma once

#include <array>
#include <filesystem>

#include "sim/base/config_reader.h"

namespace hydestoc {

/// Which Simbody integrator advances the model, and how finely. The
/// fixed-step methods split each control step into `substeps_in_flight`
/// steps, or `substeps_near_ground` while a foot is within `near_ground_m`
/// (plus the distance it falls in one control step) of the surface, where
/// the stiff contact needs them. Merson is error-controlled instead.
struct IntegratorConfig {
  enum class Method { kRungeKuttaMerson, kRungeKutta3, kRungeKutta2 };
  Method method{};
  double accuracy{};  ///< runge_kutta_merson only
  int substeps_in_flight{};
  int substeps_near_ground{};
  double near_ground_m{};
};

/// Compliant contact of a foot with the surface (pad or sea): Hunt-Crossley
/// normal force k*d^1.5*(1 + 1.5*c*d') and regularised Coulomb friction.
struct ContactConfig {
  double stiffness_n_per_m1_5{};
  double dissipation_s_per_m{};
  double friction{};
  double slip_speed_mps{};  ///< below it friction falls off linearly
};

/// Actuator noise of the reference profile (each drawn per step).
struct ActuatorNoiseConfig {
  std::array<double, 2> main_scale{};    ///< thrust multiplied by U(lo, hi)
  std::array<double, 2> main_lateral{};  ///< lateral force U(lo, hi) * thrust
  std::array<double, 2> side_scale{};    ///< side force multiplied by U(lo, hi)
};

/// Every physical figure of the vehicle and the scene (docs/vehicle-model.md), SI units.
/// No defaults here on purpose: every figure comes from the vehicle file.
/// Body-frame points have their origin at the body's bottom centre, y along
/// the axis.
struct VehicleConfig {
  double gravity_mps2{};

  double body_width_m{};
  double body_length_m{};
  double body_mass_full_kg{};           ///< includes the propellant
  double body_inertia_com_full_kgm2{};  ///< about the body's own centre of mass
  double body_com_height_m{};
  double propellant_kg{};

  double nozzle_mass_kg{};
  double nozzle_com_below_gimbal_m{};
  double nozzle_exit_below_gimbal_m{};
  double nozzle_max_angle_rad{};     ///< 15 degrees
  double nozzle_rate_limit_radps{};  ///< 0: the nozzle follows at once

  double leg_mass_kg{};
  std::array<double, 2> leg_hinge_m{};  ///< right leg; the left mirrors it
  std::array<double, 2> leg_foot_m{};

  double main_throttle_offset{};  ///< p = offset + gain * fe for fe > 0
  double main_throttle_gain{};
  double main_thrust_per_throttle_n{};
  double main_flow_kgps_per_throttle{};

  double side_dead_band{};
  double side_force_per_power_n{};
  double side_height_m{};
  double side_flow_kgps_per_power{};

  ActuatorNoiseConfig noise;
  bool zero_commands_after_touchdown{};

  double pad_half_length_m{};
  double bound_x_m{};
  double bound_top_m{};
  double tilt_limit_rad{};  ///< 35 degrees
  double max_touchdown_vy_mps{};
  ContactConfig contact;
  IntegratorConfig integrator;

  double step_s{};
};

/// Reads and validates a vehicle file (config/vehicle.yaml); throws
/// InputError naming the file and field of anything wrong.
VehicleConfig load_vehicle_config(const std::filesystem::path& file);
VehicleConfig parse_vehicle_config(const ConfigNode& root);

}  // namespace hydestoc
