#pragma once

// The reference three-loop PID of the study (docs/guidance.md, "PID gains files") on the normalised state
// (sim/normalised_state.h). Each loop is out = kp e + ki I + kd e', with e'
// the velocity-like signal of the table (not a numerical derivative) and I
// the running sum of e over steps clamped to +-integral_limit, which is the
// anti-windup: the sum cannot run away while an actuator saturates.
//   main engine:    e = target_dy - dy + c dx,  e' = -vy + c vx,
//                   fe = out (x_gain |dx| + 1)
//   side thrusters: e = -theta + c dx,  e' = -omega + c vx,  fs = -out
//   nozzle:         e = theta - c dx,   e' = omega - c vx  (coupling only when
//                   |dx| > dx_min and dy < dy_max), psi = out
// With a foot down every command is zero and the sums stand still. With
// integrate_below_m set they also stand still (at zero) while the lower foot
// is above that height: under HYDESTOC at the same height as h_switch they
// start summing when the PID takes over, not while DDPG flies.

#include <array>
#include <filesystem>
#include <optional>
#include <string>

#include "sim/base/config_reader.h"
#include "sim/signals.h"

namespace hydestoc {

struct PidLoopGains {
  double kp = 0.0, ki = 0.0, kd = 0.0;
  double x_coupling = 0.0;
};

struct PidGains {
  double integral_limit = 0.0;
  PidLoopGains main;
  double main_target_dy = 0.0;
  double main_x_gain = 0.0;
  /// Set: the main loop's error above its target becomes -sqrt(knee * |e|),
  /// a descent whose speed grows with the square root of the height (a
  /// constant deceleration) instead of in proportion to it; none: the
  /// original's linear loop.
  std::optional<double> main_descent_knee;
  PidLoopGains side;
  PidLoopGains nozzle;
  double nozzle_dx_min = 0.0;
  double nozzle_dy_max = 0.0;
  std::optional<double> integrate_below_m;  ///< none: the sums run throughout
};

PidGains load_pid_gains(const std::filesystem::path& file);
PidGains parse_pid_gains(const ConfigNode& root);
/// The gains as a file load_pid_gains() reads back to the same bits, with
/// `header` as its opening comment lines.
std::string pid_gains_yaml(const PidGains& gains, const std::string& header);

/// Copyable; reset() clears the integrators.
class Pid {
 public:
  /// `foot_m`: VehicleConfig::leg_foot_m, for integrate_below_m's height.
  Pid(const PidGains& gains, const std::array<double, 2>& foot_m)
      : gains_(gains), foot_m_(foot_m) {}
  void reset();
  ActuatorCommand command(const Measurement& m);
  const PidGains& gains() const { return gains_; }

 private:
  double loop(const PidLoopGains& g, double e, double e_dot, double& sum, bool integrate) const;

  PidGains gains_;
  std::array<double, 2> foot_m_;
  double sum_main_ = 0.0, sum_side_ = 0.0, sum_nozzle_ = 0.0;
};

}  // namespace hydestoc
