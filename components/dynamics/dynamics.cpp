#include "components/dynamics/dynamics.h"

#include <algorithm>
#include <cmath>

#include "sim/actuators.h"
#include "sim/planar.h"

namespace hydestoc {

using namespace planar;  // NOLINT: the small vector vocabulary of this file

Dynamics::Dynamics(const VehicleConfig& vehicle, const EpisodeRules& rules)
    : vehicle_(vehicle), model_(vehicle), monitor_(rules, vehicle) {}

VehicleState Dynamics::reset(const Scenario& scenario) {
  model_.reset(scenario.start, vehicle_.propellant_kg);
  monitor_.reset();
  noise_rng_ = Rng(scenario.streams.dynamics);
  actuator_noise_ = scenario.actuator_noise;
  kick_fx_n_ = scenario.kick_fx_n;
  kick_fy_n_ = scenario.kick_fy_n;
  nozzle_rad_ = 0.0;
  initial_propellant_kg_ = vehicle_.propellant_kg;
  state_ = observe_state(0);
  return state_;
}

VehicleState Dynamics::observe_state(std::int64_t step) const {
  VehicleState s;
  const RigidPose p = model_.pose();
  s.step = step;
  s.t_s = model_.time_s();
  s.x_m = p.x_m;
  s.y_m = p.y_m;
  s.vx_mps = p.vx_mps;
  s.vy_mps = p.vy_mps;
  s.theta_rad = p.theta_rad;
  s.omega_radps = p.omega_radps;
  s.propellant_kg = model_.propellant_kg();
  s.nozzle_rad = nozzle_rad_;
  for (std::size_t i = 0; i < 2; ++i) {
    s.foot_height_m[i] = model_.to_world(model_.geometry().feet[i])[1];
    s.foot_contact[i] = s.foot_height_m[i] < 0.0;
  }
  return s;
}

StepReport Dynamics::report(const std::optional<Touchdown>& touchdown) const {
  StepReport r;
  r.state = state_;
  r.touchdown = touchdown;
  r.initial_propellant_kg = initial_propellant_kg_;
  r.lowest_hull_m = std::numeric_limits<double>::infinity();
  for (const Vec2& corner : model_.geometry().corners) {
    r.lowest_hull_m = std::min(r.lowest_hull_m, model_.to_world(corner)[1]);
  }
  const Vec2 exit = rotate(nozzle_rad_, {0.0, -vehicle_.nozzle_exit_below_gimbal_m});
  const double exit_height = model_.to_world(exit)[1];
  if (exit_height < r.lowest_hull_m) {
    r.lowest_hull_m = exit_height;
    r.lowest_hull_is_nozzle = true;
  }
  for (std::size_t i = 0; i < 2; ++i)
    r.foot_x_m[i] = model_.to_world(model_.geometry().feet[i])[0];
  return r;
}

// The contact instant within the step, from the state before it and its
// acceleration (contact forces have already acted on the state after it):
// the first root in (0, dt] of y_f + v_f t + a_f t^2 / 2 over the two feet.
std::optional<Touchdown> Dynamics::find_touchdown(const VehicleState& before,
                                                  const RigidAcceleration& a) const {
  if (monitor_.touched_down() || !(state_.foot_contact[0] || state_.foot_contact[1])) {
    return std::nullopt;
  }
  const double dt = state_.t_s - before.t_s;
  double first = dt;
  for (std::size_t i = 0; i < 2; ++i) {
    if (!state_.foot_contact[i])
      continue;
    const Vec2 r = rotate(before.theta_rad, model_.geometry().feet[i]);
    const double y0 = before.foot_height_m[i];
    const double v0 = before.vy_mps + spin(before.omega_radps, r)[1];
    const double a0 =
        a.ay_mps2 + spin(a.alpha_radps2, r)[1] - before.omega_radps * before.omega_radps * r[1];
    double t = dt * y0 / (y0 - state_.foot_height_m[i]);  // linear, if the quadratic fails
    const double disc = v0 * v0 - 2.0 * a0 * y0;
    if (std::abs(a0) > 1e-12 && disc >= 0.0) {
      // Roots of (a0/2) t^2 + v0 t + y0 = 0; take the smallest in (0, dt].
      const double sq = std::sqrt(disc);
      for (double root : {(-v0 - sq) / a0, (-v0 + sq) / a0}) {
        if (root > 0.0 && root <= dt * (1.0 + 1e-9) && root < t)
          t = root;
      }
    }
    first = std::min(first, std::clamp(t, 0.0, dt));
  }
  Touchdown td;
  td.vx_mps = before.vx_mps + a.ax_mps2 * first;
  td.vy_mps = before.vy_mps + a.ay_mps2 * first;
  td.tilt_rad =
      before.theta_rad + before.omega_radps * first + 0.5 * a.alpha_radps2 * first * first;
  return td;
}

VehicleState Dynamics::step(const ActuatorCommand& command, const WindForce& wind) {
  const VehicleState before = state_;
  const bool grounded = monitor_.touched_down() && vehicle_.zero_commands_after_touchdown;
  const ActuatorCommand applied = grounded ? ActuatorCommand{} : command;
  const ActuatorNoise noise =
      actuator_noise_ ? draw_actuator_noise(vehicle_.noise, noise_rng_) : ActuatorNoise{};
  VehicleInputs inputs = actuator_inputs(vehicle_, applied, noise, nozzle_rad_);
  inputs.external_fx_n = wind.fx_n + (before.step == 0 ? kick_fx_n_ : 0.0);
  inputs.external_fy_n = wind.fy_n + (before.step == 0 ? kick_fy_n_ : 0.0);

  const double t_end = static_cast<double>(before.step + 1) * vehicle_.step_s;
  const VehicleModel::Advance advance = model_.advance_to(t_end, inputs);
  state_ = observe_state(before.step + 1);
  monitor_.observe(report(find_touchdown(before, advance.start_acceleration)));
  return state_;
}

void Dynamics::abort_as_rig_fault(const std::string& reason) {
  monitor_.end_as_rig_fault(report(std::nullopt), reason);
}

}  // namespace hydestoc
