#include "sim/vehicle_config.h"

#include <fmt/format.h>

#include <numbers>

#include "sim/base/input_error.h"

namespace hydestoc {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::array<double, 2> pair(const ConfigNode& node, std::string_view key, double min, double max) {
  const std::vector<double> values = node.numbers(key, 2, min, max);
  return {values[0], values[1]};
}

std::array<double, 2> ordered_range(const ConfigNode& node, std::string_view key, double min,
                                    double max) {
  const std::array<double, 2> range = pair(node, key, min, max);
  if (range[0] > range[1]) {
    throw InputError(fmt::format("{}: {}: expected [low, high] with low <= high, got [{}, {}]",
                                 node.origin(), node.path_of(key), range[0], range[1]));
  }
  return range;
}

IntegratorConfig parse_integrator(const ConfigNode& node) {
  IntegratorConfig out;
  const std::string method =
      node.choice("method", {"runge_kutta_merson", "runge_kutta_3", "runge_kutta_2"});
  out.method = method == "runge_kutta_merson" ? IntegratorConfig::Method::kRungeKuttaMerson
               : method == "runge_kutta_3"    ? IntegratorConfig::Method::kRungeKutta3
                                              : IntegratorConfig::Method::kRungeKutta2;
  out.accuracy = node.number("accuracy", 1e-12, 1e-1);
  out.substeps_in_flight = static_cast<int>(node.integer("substeps_in_flight", 1, 1000));
  out.substeps_near_ground = static_cast<int>(node.integer("substeps_near_ground", 1, 1000));
  out.near_ground_m = node.number("near_ground_m", 0.0, 1e3);
  return out;
}

}  // namespace

VehicleConfig parse_vehicle_config(const ConfigNode& root) {
  VehicleConfig c;
  c.gravity_mps2 = root.number("gravity_mps2", 0.0, 100.0);
  c.step_s = root.number("step_s", 1e-4, 1.0);

  const ConfigNode body = root.child("body");
  c.body_width_m = body.number("width_m", 0.01, 100.0);
  c.body_length_m = body.number("length_m", 0.1, 1000.0);
  c.body_mass_full_kg = body.number("mass_full_kg", 0.01, 1e6);
  c.body_inertia_com_full_kgm2 = body.number("inertia_com_full_kgm2", 1e-6, 1e9);
  c.body_com_height_m = body.number("com_height_m", 0.0, c.body_length_m);
  c.propellant_kg = root.number("propellant_kg", 0.0, c.body_mass_full_kg);
  if (c.propellant_kg >= c.body_mass_full_kg) {
    throw InputError(
        fmt::format("{}: propellant_kg: expected less than body.mass_full_kg ({}), got {}",
                    root.origin(), c.body_mass_full_kg, c.propellant_kg));
  }

  const ConfigNode nozzle = root.child("nozzle");
  c.nozzle_mass_kg = nozzle.number("mass_kg", 0.0, 1e6);
  c.nozzle_com_below_gimbal_m = nozzle.number("com_below_gimbal_m", 0.0, 100.0);
  c.nozzle_exit_below_gimbal_m = nozzle.number("exit_below_gimbal_m", 0.0, 100.0);
  c.nozzle_max_angle_rad = nozzle.number("max_angle_deg", 0.0, 89.0) * kDeg;
  c.nozzle_rate_limit_radps = nozzle.number("rate_limit_dps", 0.0, 1e6) * kDeg;

  const ConfigNode legs = root.child("legs");
  c.leg_mass_kg = legs.number("mass_kg", 0.0, 1e6);
  c.leg_hinge_m = pair(legs, "hinge_m", 0.0, 1000.0);
  c.leg_foot_m = pair(legs, "foot_m", -1000.0, 1000.0);
  if (c.leg_foot_m[0] <= 0.0) {
    throw InputError(fmt::format("{}: legs.foot_m: expected a right foot at x > 0, got x = {}",
                                 root.origin(), c.leg_foot_m[0]));
  }

  const ConfigNode main = root.child("main_engine");
  c.main_throttle_offset = main.number("throttle_offset", 0.0, 1.0);
  c.main_throttle_gain = main.number("throttle_gain", 0.0, 1.0);
  c.main_thrust_per_throttle_n = main.number("thrust_per_throttle_n", 0.0, 1e8);
  c.main_flow_kgps_per_throttle = main.number("flow_kgps_per_throttle", 0.0, 1e6);

  const ConfigNode side = root.child("side_thrusters");
  c.side_dead_band = side.number("dead_band", 0.0, 1.0);
  c.side_force_per_power_n = side.number("force_per_power_n", 0.0, 1e8);
  c.side_height_m = side.number("height_m", 0.0, c.body_length_m);
  c.side_flow_kgps_per_power = side.number("flow_kgps_per_power", 0.0, 1e6);

  const ConfigNode noise = root.child("actuator_noise");
  c.noise.main_scale = ordered_range(noise, "main_scale", 0.0, 10.0);
  c.noise.main_lateral = ordered_range(noise, "main_lateral", -10.0, 10.0);
  c.noise.side_scale = ordered_range(noise, "side_scale", 0.0, 10.0);

  c.zero_commands_after_touchdown = root.boolean("zero_commands_after_touchdown");

  const ConfigNode scene = root.child("scene");
  c.pad_half_length_m = scene.number("pad_half_length_m", 0.0, 1e4);
  c.bound_x_m = scene.number("bound_x_m", 0.1, 1e6);
  c.bound_top_m = scene.number("bound_top_m", 0.1, 1e6);
  c.tilt_limit_rad = scene.number("tilt_limit_deg", 1.0, 180.0) * kDeg;
  c.max_touchdown_vy_mps = scene.number("max_touchdown_vy_mps", 0.0, 1e3);

  const ConfigNode contact = root.child("contact");
  c.contact.stiffness_n_per_m1_5 = contact.number("stiffness_n_per_m1_5", 1.0, 1e12);
  c.contact.dissipation_s_per_m = contact.number("dissipation_s_per_m", 0.0, 1e3);
  c.contact.friction = contact.number("friction", 0.0, 10.0);
  c.contact.slip_speed_mps = contact.number("slip_speed_mps", 1e-6, 10.0);

  c.integrator = parse_integrator(root.child("integrator"));
  root.check_no_unknown_keys();
  return c;
}

VehicleConfig load_vehicle_config(const std::filesystem::path& file) {
  return parse_vehicle_config(ConfigNode::load_file(file));
}

}  // namespace hydestoc
