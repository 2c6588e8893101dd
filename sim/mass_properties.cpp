#include "sim/mass_properties.h"

#include <cmath>

namespace hydestoc {

MassProperties2d vehicle_mass_properties(const VehicleConfig& c, double propellant_kg) {
  const double body_mass = c.body_mass_full_kg - (c.propellant_kg - propellant_kg);
  const double body_inertia = c.body_inertia_com_full_kgm2 * body_mass / c.body_mass_full_kg;
  const double leg_cx = 0.5 * (c.leg_hinge_m[0] + c.leg_foot_m[0]);
  const double leg_cy = 0.5 * (c.leg_hinge_m[1] + c.leg_foot_m[1]);
  const double leg_dx = c.leg_foot_m[0] - c.leg_hinge_m[0];
  const double leg_dy = c.leg_foot_m[1] - c.leg_hinge_m[1];
  const double leg_length_sq = leg_dx * leg_dx + leg_dy * leg_dy;
  const double nozzle_y = -c.nozzle_com_below_gimbal_m;

  MassProperties2d out;
  out.mass_kg = body_mass + 2.0 * c.leg_mass_kg + c.nozzle_mass_kg;
  out.com_height_m = (body_mass * c.body_com_height_m + 2.0 * c.leg_mass_kg * leg_cy +
                      c.nozzle_mass_kg * nozzle_y) /
                     out.mass_kg;
  const double h = out.com_height_m;
  const double leg_offset_sq = leg_cx * leg_cx + (leg_cy - h) * (leg_cy - h);
  out.inertia_kgm2 = body_inertia + body_mass * std::pow(c.body_com_height_m - h, 2) +
                     2.0 * c.leg_mass_kg * (leg_length_sq / 12.0 + leg_offset_sq) +
                     c.nozzle_mass_kg * std::pow(nozzle_y - h, 2);
  return out;
}

}  // namespace hydestoc
