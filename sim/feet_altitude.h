#pragma once

// How high the vehicle's lower foot is over the surface, as guidance sees it
// (from a measurement): what the arbiter switches on at h_switch and what
// bounds the PID's integration (components/pid/pid.h), so both agree.

#include <algorithm>
#include <array>

#include "sim/planar.h"
#include "sim/signals.h"

namespace hydestoc {

/// `foot_m` is the right foot relative to the body's bottom centre in the
/// body frame (VehicleConfig::leg_foot_m); the left mirrors it.
inline double feet_altitude_m(const Measurement& m, const std::array<double, 2>& foot_m) {
  const double left = m.y_m + planar::rotate(m.theta_rad, {-foot_m[0], foot_m[1]})[1];
  const double right = m.y_m + planar::rotate(m.theta_rad, {foot_m[0], foot_m[1]})[1];
  return std::min(left, right);
}

}  // namespace hydestoc
