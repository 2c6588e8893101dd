#pragma once

// A small guidance law that exists to show how a law joins the suite
// (docs/adding-a-law.md); it is built for the tests only. It descends at a
// speed proportional to the height of the body's bottom, with a floor:
//   vy_target = -max(min_speed, speed_per_metre * y),
//   fe = throttle_hover + throttle_gain * (vy_target - vy),
// holds the body upright with the nozzle and steers it over the pad with the
// side thrusters:
//   psi = tilt_gain * theta + tilt_rate_gain * omega,
//   fs = psi - x_gain * x - vx_gain * vx.
// With a foot down every command is zero. It has no state: reset() has
// nothing to clear.

#include <filesystem>

#include "sim/signals.h"

namespace hydestoc {

struct DescentSettings {
  double speed_per_metre = 0.0;  ///< 1/s
  double min_speed_mps = 0.0;
  double throttle_hover = 0.0;
  double throttle_gain = 0.0;   ///< per m/s
  double tilt_gain = 0.0;       ///< per rad
  double tilt_rate_gain = 0.0;  ///< per rad/s
  double x_gain = 0.0;          ///< per m
  double vx_gain = 0.0;         ///< per m/s
};

/// Reads a descent settings file (tests/laws/descent/descent.yaml);
/// refused naming the file and the field.
DescentSettings load_descent_settings(const std::filesystem::path& file);

ActuatorCommand descent_command(const DescentSettings& s, const Measurement& m);

}  // namespace hydestoc
