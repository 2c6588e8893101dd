#include "components/mpc/plan_model.h"

#include "sim/mass_properties.h"

namespace hydestoc {

PlanModel plan_model(const VehicleConfig& v, double propellant_kg) {
  const MassProperties2d mp = vehicle_mass_properties(v, propellant_kg);
  PlanModel m;
  m.mass_kg = mp.mass_kg;
  m.com_height_m = mp.com_height_m;
  m.inertia_kgm2 = mp.inertia_kgm2;
  m.gravity_mps2 = v.gravity_mps2;
  m.thrust_per_throttle_n = v.main_thrust_per_throttle_n;
  m.side_force_n = v.side_force_per_power_n;
  m.side_lever_m = v.side_height_m - mp.com_height_m;
  m.foot_x_m = v.leg_foot_m[0];
  m.foot_y_m = v.leg_foot_m[1];
  return m;
}

PlanState<double> plan_state(const PlanModel& model, const Measurement& m) {
  const double h = model.com_height_m;
  const double c = std::cos(m.theta_rad), s = std::sin(m.theta_rad);
  return PlanState<double>{m.x_m - h * s,
                           m.y_m + h * c,
                           m.vx_mps - h * c * m.omega_radps,
                           m.vy_mps - h * s * m.omega_radps,
                           m.theta_rad,
                           m.omega_radps};
}

}  // namespace hydestoc
