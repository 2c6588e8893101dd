#include "components/pid/pid.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim/feet_altitude.h"
#include "sim/normalised_state.h"

namespace hydestoc {
namespace {

PidLoopGains parse_loop(const ConfigNode& node) {
  PidLoopGains g;
  g.kp = node.number("kp", -1e4, 1e4);
  g.ki = node.number("ki", -1e4, 1e4);
  g.kd = node.number("kd", -1e4, 1e4);
  g.x_coupling = node.number("x_coupling", -1e3, 1e3);
  return g;
}

}  // namespace

PidGains parse_pid_gains(const ConfigNode& root) {
  PidGains g;
  g.integral_limit = root.number("integral_limit", 0.0, 1e6);
  const ConfigNode main = root.child("main_engine");
  g.main = parse_loop(main);
  g.main_target_dy = main.number("target_dy", -10.0, 10.0);
  g.main_x_gain = main.number("x_gain", 0.0, 1e4);
  if (main.has("descent_knee"))
    g.main_descent_knee = main.number("descent_knee", 1e-6, 1e3);
  g.side = parse_loop(root.child("side_thrusters"));
  const ConfigNode nozzle = root.child("nozzle");
  g.nozzle = parse_loop(nozzle);
  g.nozzle_dx_min = nozzle.number("dx_min", 0.0, 10.0);
  g.nozzle_dy_max = nozzle.number("dy_max", -10.0, 10.0);
  if (root.has("integrate_below_m"))
    g.integrate_below_m = root.number("integrate_below_m", 0.0, 1e4);
  root.check_no_unknown_keys();
  return g;
}

PidGains load_pid_gains(const std::filesystem::path& file) {
  return parse_pid_gains(ConfigNode::load_file(file));
}

std::string pid_gains_yaml(const PidGains& g, const std::string& header) {
  // {} prints the shortest decimal that reads back to the same double.
  const auto loop = [](const char* name, const PidLoopGains& l) {
    return fmt::format("{}:\n  kp: {}\n  ki: {}\n  kd: {}\n  x_coupling: {}\n", name, l.kp, l.ki,
                       l.kd, l.x_coupling);
  };
  std::string out;
  std::string line;
  for (std::istringstream in(header); std::getline(in, line);)
    out += "# " + line + "\n";
  out += "# Format: config/FORMATS.md (\"PID gains\").\n";
  out += fmt::format("integral_limit: {}\n", g.integral_limit);
  out += loop("main_engine", g.main);
  out += fmt::format("  target_dy: {}\n  x_gain: {}\n", g.main_target_dy, g.main_x_gain);
  if (g.main_descent_knee)
    out += fmt::format("  descent_knee: {}\n", *g.main_descent_knee);
  out += loop("side_thrusters", g.side);
  out += loop("nozzle", g.nozzle);
  out += fmt::format("  dx_min: {}\n  dy_max: {}\n", g.nozzle_dx_min, g.nozzle_dy_max);
  if (g.integrate_below_m)
    out += fmt::format("integrate_below_m: {}\n", *g.integrate_below_m);
  return out;
}

void Pid::reset() {
  sum_main_ = sum_side_ = sum_nozzle_ = 0.0;
}

double Pid::loop(const PidLoopGains& g, double e, double e_dot, double& sum, bool integrate) const {
  if (integrate)
    sum = std::clamp(sum + e, -gains_.integral_limit, gains_.integral_limit);
  return g.kp * e + g.ki * sum + g.kd * e_dot;
}

ActuatorCommand Pid::command(const Measurement& m) {
  if (m.foot_contact[0] || m.foot_contact[1])
    return ActuatorCommand{};
  const NormalisedState s = normalise(m);
  const PidGains& g = gains_;
  const bool integrate =
      !g.integrate_below_m || feet_altitude_m(m, foot_m_) <= *g.integrate_below_m;

  double main_e = g.main_target_dy - s.dy + g.main.x_coupling * s.dx;
  if (g.main_descent_knee && main_e < 0.0)
    main_e = -std::sqrt(*g.main_descent_knee * -main_e);
  const double main_out =
      loop(g.main, main_e, -s.vy + g.main.x_coupling * s.vx, sum_main_, integrate);
  const double side_out = loop(g.side, -s.theta + g.side.x_coupling * s.dx,
                               -s.omega + g.side.x_coupling * s.vx, sum_side_, integrate);
  const bool couple = std::abs(s.dx) > g.nozzle_dx_min && s.dy < g.nozzle_dy_max;
  const double c = couple ? g.nozzle.x_coupling : 0.0;
  const double nozzle_out =
      loop(g.nozzle, s.theta - c * s.dx, s.omega - c * s.vx, sum_nozzle_, integrate);

  ActuatorCommand out;
  out.fe = main_out * (g.main_x_gain * std::abs(s.dx) + 1.0);
  out.fs = -side_out;
  out.psi_rad = nozzle_out;
  return out;
}

}  // namespace hydestoc
