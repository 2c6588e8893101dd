#include "components/bus/convert.h"

#include <fmt/format.h>

#include <algorithm>

#include "sim/base/input_error.h"

namespace hydestoc::bus {

hydestoc_msg_VehicleState to_msg(const VehicleState& s) {
  hydestoc_msg_VehicleState m{};
  m.step = s.step;
  m.t_s = s.t_s;
  m.x_m = s.x_m;
  m.y_m = s.y_m;
  m.vx_mps = s.vx_mps;
  m.vy_mps = s.vy_mps;
  m.theta_rad = s.theta_rad;
  m.omega_radps = s.omega_radps;
  m.propellant_kg = s.propellant_kg;
  m.nozzle_rad = s.nozzle_rad;
  m.foot_contact_left = s.foot_contact[0];
  m.foot_contact_right = s.foot_contact[1];
  m.foot_height_left_m = s.foot_height_m[0];
  m.foot_height_right_m = s.foot_height_m[1];
  return m;
}

VehicleState from_msg(const hydestoc_msg_VehicleState& m) {
  VehicleState s;
  s.step = m.step;
  s.t_s = m.t_s;
  s.x_m = m.x_m;
  s.y_m = m.y_m;
  s.vx_mps = m.vx_mps;
  s.vy_mps = m.vy_mps;
  s.theta_rad = m.theta_rad;
  s.omega_radps = m.omega_radps;
  s.propellant_kg = m.propellant_kg;
  s.nozzle_rad = m.nozzle_rad;
  s.foot_contact = {m.foot_contact_left, m.foot_contact_right};
  s.foot_height_m = {m.foot_height_left_m, m.foot_height_right_m};
  return s;
}

hydestoc_msg_Measurement to_msg(const Measurement& s) {
  hydestoc_msg_Measurement m{};
  m.step = s.step;
  m.x_m = s.x_m;
  m.y_m = s.y_m;
  m.vx_mps = s.vx_mps;
  m.vy_mps = s.vy_mps;
  m.theta_rad = s.theta_rad;
  m.omega_radps = s.omega_radps;
  m.foot_contact_left = s.foot_contact[0];
  m.foot_contact_right = s.foot_contact[1];
  m.propellant_kg = s.propellant_kg;
  return m;
}

Measurement from_msg(const hydestoc_msg_Measurement& m) {
  Measurement s;
  s.step = m.step;
  s.x_m = m.x_m;
  s.y_m = m.y_m;
  s.vx_mps = m.vx_mps;
  s.vy_mps = m.vy_mps;
  s.theta_rad = m.theta_rad;
  s.omega_radps = m.omega_radps;
  s.foot_contact = {m.foot_contact_left, m.foot_contact_right};
  s.propellant_kg = m.propellant_kg;
  return s;
}

ActuatorCommand command_of(const hydestoc_msg_GuidanceCommand& m) {
  return ActuatorCommand{m.fe, m.fs, m.psi_rad};
}

hydestoc_msg_EpisodeResult to_msg(const EpisodeResult& r) {
  hydestoc_msg_EpisodeResult m{};
  m.outcome = static_cast<std::uint8_t>(
      std::find(kAllOutcomes.begin(), kAllOutcomes.end(), r.outcome) - kAllOutcomes.begin());
  copy_text(m.reason, r.reason);
  m.steps = r.steps;
  m.time_s = r.time_s;
  m.miss_m = r.miss_m;
  m.touched_down = r.touched_down;
  m.td_vx_mps = r.td_vx_mps;
  m.td_vy_mps = r.td_vy_mps;
  m.td_tilt_rad = r.td_tilt_rad;
  m.td_time_s = r.td_time_s;
  m.max_tilt_rad = r.max_tilt_rad;
  m.fuel_kg = r.fuel_kg;
  m.fitness = r.fitness;
  return m;
}

EpisodeResult from_msg(const hydestoc_msg_EpisodeResult& m) {
  EpisodeResult r;
  if (m.outcome >= kAllOutcomes.size()) {
    throw InputError(fmt::format("an episode result's outcome {} is none of the {} known",
                                 m.outcome, kAllOutcomes.size()));
  }
  r.outcome = kAllOutcomes[m.outcome];
  r.reason = m.reason;
  r.steps = m.steps;
  r.time_s = m.time_s;
  r.miss_m = m.miss_m;
  r.touched_down = m.touched_down;
  r.td_vx_mps = m.td_vx_mps;
  r.td_vy_mps = m.td_vy_mps;
  r.td_tilt_rad = m.td_tilt_rad;
  r.td_time_s = m.td_time_s;
  r.max_tilt_rad = m.max_tilt_rad;
  r.fuel_kg = m.fuel_kg;
  r.fitness = m.fitness;
  return r;
}

hydestoc_msg_ArbiterChange to_msg(const ArbiterChange& c) {
  hydestoc_msg_ArbiterChange m{};
  if (c.rule)
    copy_text(m.rule, rule_name(*c.rule));
  m.set_h_switch = c.h_switch_m.has_value();
  m.h_switch_m = c.h_switch_m.value_or(0.0);
  m.set_tvc = c.tvc.has_value();
  m.tvc = c.tvc.value_or(true);
  return m;
}

ArbiterChange from_msg(const hydestoc_msg_ArbiterChange& m) {
  ArbiterChange c;
  if (m.rule[0] != '\0')
    c.rule = parse_rule(m.rule, "the change's rule");
  if (m.set_h_switch)
    c.h_switch_m = m.h_switch_m;
  if (m.set_tvc)
    c.tvc = m.tvc;
  return c;
}

}  // namespace hydestoc::bus
