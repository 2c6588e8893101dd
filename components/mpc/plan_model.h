#pragma once

// The planar model the MPC plans with: one rigid body of the vehicle's
// mass, centre-of-mass height and inertia at the measured propellant (held
// over the horizon: a plan burns well under a tenth of the mass), under
// gravity, the main thrust at the gimbal along the nozzle axis and the side
// force perpendicular to the body at the thrusters' height. The forces are
// the mean ones: the plan's throttle and side power are continuous, and the
// guidance realises the values its actuators cannot hold (the engine's
// off/minimum gap, the side thrusters' dead band) as pulse trains of that
// mean. Templated on the scalar so that Ceres differentiates it.
//   m a      = T (-sin(theta + psi), cos(theta + psi)) + Fs (cos theta, sin theta) - m g e_y
//   I alpha  = -h T sin(psi) - l Fs
// with h the gimbal's distance below the centre of mass and l the thrusters'
// height above it. States are of the centre of mass; poses of the vehicle model
// (the body's bottom centre) convert both ways.

#include <cmath>

#include "sim/signals.h"
#include "sim/vehicle_config.h"

namespace hydestoc {

struct PlanModel {
  double mass_kg = 0.0;
  double com_height_m = 0.0;  ///< h: above the bottom centre (the gimbal)
  double inertia_kgm2 = 0.0;
  double gravity_mps2 = 0.0;
  double thrust_per_throttle_n = 0.0;
  double side_force_n = 0.0;  ///< at full power
  double side_lever_m = 0.0;  ///< l: thrusters above the centre of mass
  double foot_x_m = 0.0;      ///< feet at (+-foot_x, foot_y) in the body frame
  double foot_y_m = 0.0;
};

/// The model at `propellant_kg` left in the tank.
PlanModel plan_model(const VehicleConfig& vehicle, double propellant_kg);

template <typename T>
struct PlanState {
  T x, y, vx, vy, theta, omega;  ///< centre of mass; tilt counter-clockwise
};

/// The centre-of-mass state of a measured pose.
PlanState<double> plan_state(const PlanModel& model, const Measurement& m);

/// Mean actuator values over a stretch of the plan.
template <typename T>
struct PlanControl {
  T throttle;  ///< p, thrust = p * thrust_per_throttle
  T side;      ///< signed power in [-1, 1]
  T nozzle;    ///< psi, rad, relative to the body axis
};

template <typename T>
PlanState<T> plan_derivative(const PlanModel& model, const PlanState<T>& s,
                             const PlanControl<T>& c) {
  using std::cos;
  using std::sin;
  const T thrust = c.throttle * model.thrust_per_throttle_n;
  const T side = c.side * model.side_force_n;
  const T thrust_angle = s.theta + c.nozzle;
  const T fx = -thrust * sin(thrust_angle) + side * cos(s.theta);
  const T fy = thrust * cos(thrust_angle) + side * sin(s.theta);
  const T torque = -model.com_height_m * thrust * sin(c.nozzle) - model.side_lever_m * side;
  return PlanState<T>{s.vx,
                      s.vy,
                      fx / model.mass_kg,
                      fy / model.mass_kg - model.gravity_mps2,
                      s.omega,
                      torque / model.inertia_kgm2};
}

/// One explicit midpoint (second-order Runge-Kutta) step of `dt`.
template <typename T>
PlanState<T> plan_step(const PlanModel& model, const PlanState<T>& s, const PlanControl<T>& c,
                       const T& dt) {
  const PlanState<T> k1 = plan_derivative(model, s, c);
  const T half = 0.5 * dt;
  const PlanState<T> mid{s.x + half * k1.x,   s.y + half * k1.y,         s.vx + half * k1.vx,
                         s.vy + half * k1.vy, s.theta + half * k1.theta, s.omega + half * k1.omega};
  const PlanState<T> k2 = plan_derivative(model, mid, c);
  return PlanState<T>{s.x + dt * k2.x,   s.y + dt * k2.y,         s.vx + dt * k2.vx,
                      s.vy + dt * k2.vy, s.theta + dt * k2.theta, s.omega + dt * k2.omega};
}

/// The body's bottom centre (the vehicle model's pose) of a centre-of-mass state.
template <typename T>
PlanState<T> bottom_pose(const PlanModel& model, const PlanState<T>& s) {
  using std::cos;
  using std::sin;
  const double h = model.com_height_m;
  return PlanState<T>{s.x + h * sin(s.theta),
                      s.y - h * cos(s.theta),
                      s.vx + h * cos(s.theta) * s.omega,
                      s.vy + h * sin(s.theta) * s.omega,
                      s.theta,
                      s.omega};
}

/// Height above the pad of the midpoint between the feet.
template <typename T>
T feet_height(const PlanModel& model, const PlanState<T>& bottom) {
  using std::cos;
  return bottom.y + model.foot_y_m * cos(bottom.theta);
}

/// Height above the pad of the lower foot (smooth through theta = 0).
template <typename T>
T lower_foot_height(const PlanModel& model, const PlanState<T>& bottom) {
  using std::sin;
  using std::sqrt;
  const T s = sin(bottom.theta);
  return feet_height(model, bottom) - model.foot_x_m * sqrt(s * s + 1e-8);
}

}  // namespace hydestoc
