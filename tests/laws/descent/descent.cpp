#include "tests/laws/descent/descent.h"

#include <algorithm>

#include "sim/base/config_reader.h"

namespace hydestoc {

DescentSettings load_descent_settings(const std::filesystem::path& file) {
  const ConfigNode c = ConfigNode::load_file(file);
  DescentSettings s;
  s.speed_per_metre = c.number("speed_per_metre", 0.0, 10.0);
  s.min_speed_mps = c.number("min_speed_mps", 0.0, 5.0);
  s.throttle_hover = c.number("throttle_hover", 0.0, 1.0);
  s.throttle_gain = c.number("throttle_gain", 0.0, 10.0);
  s.tilt_gain = c.number("tilt_gain", 0.0, 100.0);
  s.tilt_rate_gain = c.number("tilt_rate_gain", 0.0, 100.0);
  s.x_gain = c.number("x_gain", 0.0, 100.0);
  s.vx_gain = c.number("vx_gain", 0.0, 100.0);
  c.check_no_unknown_keys();
  return s;
}

ActuatorCommand descent_command(const DescentSettings& s, const Measurement& m) {
  if (m.foot_contact[0] || m.foot_contact[1])
    return {};
  const double vy_target = -std::max(s.min_speed_mps, s.speed_per_metre * m.y_m);
  const double upright = s.tilt_gain * m.theta_rad + s.tilt_rate_gain * m.omega_radps;
  const double steer = upright - s.x_gain * m.x_m - s.vx_gain * m.vx_mps;
  return {s.throttle_hover + s.throttle_gain * (vy_target - m.vy_mps), steer, upright};
}

}  // namespace hydestoc
