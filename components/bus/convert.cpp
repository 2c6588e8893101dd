#include "components/bus/convert.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "sim/base/input_error.h"

namespace hydestoc::bus {

namespace {

// Each pair of fields of a message and its value, walked once for both
// directions: `copy(wire, value)` writes one from the other (to_msg: the
// wire from the value; from_msg: the other way).
template <typename Msg, typename Value, typename Copy>
void each_observed(Msg& m, Value& v, Copy copy) {
  copy(m.step, v.step);
  copy(m.x_m, v.x_m);
  copy(m.y_m, v.y_m);
  copy(m.vx_mps, v.vx_mps);
  copy(m.vy_mps, v.vy_mps);
  copy(m.theta_rad, v.theta_rad);
  copy(m.omega_radps, v.omega_radps);
  copy(m.foot_contact_left, v.foot_contact[0]);
  copy(m.foot_contact_right, v.foot_contact[1]);
  copy(m.propellant_kg, v.propellant_kg);
}

template <typename Msg, typename Value, typename Copy>
void each_state_field(Msg& m, Value& v, Copy copy) {
  each_observed(m, v, copy);
  copy(m.t_s, v.t_s);
  copy(m.nozzle_rad, v.nozzle_rad);
  copy(m.foot_height_left_m, v.foot_height_m[0]);
  copy(m.foot_height_right_m, v.foot_height_m[1]);
}

template <typename Msg, typename Value, typename Copy>
void each_result_field(Msg& m, Value& r, Copy copy) {
  copy(m.steps, r.steps);
  copy(m.time_s, r.time_s);
  copy(m.miss_m, r.miss_m);
  copy(m.touched_down, r.touched_down);
  copy(m.td_vx_mps, r.td_vx_mps);
  copy(m.td_vy_mps, r.td_vy_mps);
  copy(m.td_tilt_rad, r.td_tilt_rad);
  copy(m.td_time_s, r.td_time_s);
  copy(m.max_tilt_rad, r.max_tilt_rad);
  copy(m.fuel_kg, r.fuel_kg);
  copy(m.fitness, r.fitness);
}

constexpr auto kToWire = [](auto& wire, const auto& value) { wire = value; };
constexpr auto kFromWire = [](const auto& wire, auto& value) { value = wire; };

/// Whether every floating-point field `walk` visits in `m` is finite.
template <typename Value, typename Msg, typename Walk>
bool all_finite(const Msg& m, Walk walk) {
  bool finite = true;
  Value unused;
  walk(m, unused, [&](const auto& wire, auto&) {
    if constexpr (std::is_floating_point_v<std::decay_t<decltype(wire)>>)
      finite = finite && std::isfinite(wire);
  });
  return finite;
}

}  // namespace

bool usable(const hydestoc_msg_VehicleState& m) {
  return all_finite<VehicleState>(
      m, [](const auto& msg, auto& value, auto copy) { each_state_field(msg, value, copy); });
}

bool usable(const hydestoc_msg_Measurement& m) {
  return all_finite<Measurement>(
      m, [](const auto& msg, auto& value, auto copy) { each_observed(msg, value, copy); });
}

bool usable(const hydestoc_msg_WindForce& m) {
  return std::isfinite(m.fx_n) && std::isfinite(m.fy_n);
}

hydestoc_msg_VehicleState to_msg(const VehicleState& s) {
  hydestoc_msg_VehicleState m{};
  each_state_field(m, s, kToWire);
  return m;
}

VehicleState from_msg(const hydestoc_msg_VehicleState& m) {
  VehicleState s;
  each_state_field(m, s, kFromWire);
  return s;
}

hydestoc_msg_Measurement to_msg(const Measurement& s) {
  hydestoc_msg_Measurement m{};
  each_observed(m, s, kToWire);
  return m;
}

Measurement from_msg(const hydestoc_msg_Measurement& m) {
  Measurement s;
  each_observed(m, s, kFromWire);
  return s;
}

ActuatorCommand command_of(const hydestoc_msg_GuidanceCommand& m) {
  return ActuatorCommand{m.fe, m.fs, m.psi_rad};
}

hydestoc_msg_WindForce to_msg(const WindForce& f) {
  hydestoc_msg_WindForce m{};
  m.fx_n = f.fx_n;
  m.fy_n = f.fy_n;
  return m;
}

hydestoc_msg_EpisodeResult to_msg(const EpisodeResult& r) {
  hydestoc_msg_EpisodeResult m{};
  m.outcome = static_cast<std::uint8_t>(
      std::find(kAllOutcomes.begin(), kAllOutcomes.end(), r.outcome) - kAllOutcomes.begin());
  copy_text(m.reason, r.reason);
  each_result_field(m, r, kToWire);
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
  each_result_field(m, r, kFromWire);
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

void put_arbiter_settings(hydestoc_msg_EpisodeStart& start, const ArbiterSettings& s) {
  copy_text(start.rule, rule_name(s.rule));
  start.h_switch_m = s.h_switch_m;
  start.tvc = s.tvc;
  start.latch = s.latch;
  start.blend_steps = s.blend_steps;
  start.side_modulation = static_cast<std::uint8_t>(s.side_modulation);
}

ArbiterSettings arbiter_settings_of(const hydestoc_msg_EpisodeStart& start) {
  if (start.side_modulation > static_cast<std::uint8_t>(SideModulation::kSigmaDelta))
    throw InputError(fmt::format("unknown side modulation {}", start.side_modulation));
  return ArbiterSettings{parse_rule(start.rule, "the episode start's rule"),
                         start.h_switch_m,
                         start.tvc,
                         start.latch,
                         start.blend_steps,
                         static_cast<SideModulation>(start.side_modulation)};
}

}  // namespace hydestoc::bus
