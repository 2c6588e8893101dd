#include "components/arbiter/arbiter.h"

#include <algorithm>
#include <cmath>

#include "sim/feet_altitude.h"

namespace hydestoc {
namespace {

bool usable(const GuidanceCommands& commands, const std::string& source) {
  const auto it = commands.find(source);
  if (it == commands.end())
    return false;
  const ActuatorCommand& c = it->second;
  return std::isfinite(c.fe) && std::isfinite(c.fs) && std::isfinite(c.psi_rad);
}

}  // namespace

Arbiter::Arbiter(const ArbiterSettings& settings, const VehicleConfig& vehicle)
    : configured_(settings),
      settings_(settings),
      foot_m_(vehicle.leg_foot_m),
      nozzle_max_rad_(vehicle.nozzle_max_angle_rad),
      blend_(settings.blend_steps),
      modulator_(settings.side_modulation, vehicle.side_dead_band) {}

void Arbiter::reset() {
  settings_ = configured_;
  latched_ = false;
  blend_.reset();
  modulator_.reset();
  fallbacks_ = 0;
  last_ = Selection{};
}

void Arbiter::apply(const ArbiterChange& change) {
  settings_ = changed(settings_, change);
}

ActuatorCommand Arbiter::clamp(const ActuatorCommand& c) const {
  ActuatorCommand out;
  out.fe = std::clamp(c.fe, 0.0, 1.0);
  out.fs = std::clamp(c.fs, -1.0, 1.0);
  out.psi_rad = settings_.tvc ? std::clamp(c.psi_rad, -nozzle_max_rad_, nozzle_max_rad_) : 0.0;
  return out;
}

Selection Arbiter::select(const Measurement& m, const GuidanceCommands& commands) {
  static const std::string pid = kPidSource;
  const GuidanceRule& rule = settings_.rule;
  const std::string* wanted = &rule.upper;
  const std::string* other = nullptr;
  if (!rule.lower.empty()) {
    const bool below = feet_altitude_m(m, foot_m_) <= settings_.h_switch_m;
    if (below && settings_.latch)
      latched_ = true;
    const bool lower = below || latched_;
    wanted = lower ? &rule.lower : &rule.upper;
    other = lower ? &rule.upper : &rule.lower;
  }
  // The fallback order: the rule's other source, pid, then any other by name
  // (no copies: this runs every step).
  const std::string* chosen = nullptr;
  for (const std::string* name : {wanted, other, &pid}) {
    if (name && usable(commands, *name)) {
      chosen = name;
      break;
    }
  }
  for (auto it = commands.begin(); !chosen && it != commands.end(); ++it) {
    if (usable(commands, it->first))
      chosen = &it->first;
  }
  Selection s;
  if (!chosen)
    return s;
  s.source = *chosen;
  if (*chosen != *wanted) {
    s.fell_back = true;
    ++fallbacks_;
  }
  // Blended in range: a source's raw command may lie far outside it.
  const std::string from = blend_.blend_from(s.source);
  const bool has_old = !from.empty() && usable(commands, from);
  const ActuatorCommand old_command = has_old ? clamp(commands.at(from)) : ActuatorCommand{};
  s.command =
      blend_.blend(s.source, clamp(commands.at(s.source)), has_old ? &old_command : nullptr);
  s.fs_commanded = s.command->fs;
  s.command->fs = modulator_.modulate(s.command->fs);
  last_ = s;
  return s;
}

Selection Arbiter::select_or_hold(const Measurement& m, const GuidanceCommands& commands) {
  Selection s = select(m, commands);
  if (s.command || !last_.command)
    return s;
  s = last_;
  s.command = clamp(*s.command);  // a change to TVC applies to it too
  s.fell_back = true;
  ++fallbacks_;
  return s;
}

}  // namespace hydestoc
