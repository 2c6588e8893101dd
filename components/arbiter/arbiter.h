#pragma once

// The HYDESTOC arbiter: picks each step's actuator command from the
// guidance sources its rule names (guidance_rule.h): one source, or an upper
// one while the lower foot is above h_switch and a lower one at or below it,
// re-tested every step (optionally latched: once the lower source has taken
// over it keeps the vehicle); HYDESTOC is ddpg over pid. The altitude is
// computed from the measurement, never the truth. A missing or non-finite
// command from the selected source falls back (the rule's order) and is
// counted; with no usable source the step is a rig fault. Every command is
// clamped to its range, and with TVC off the nozzle is held at zero. With
// blend_steps > 0 a change of source is blended over that many steps
// (handover_blend.h), and the side command is modulated through the dead
// band (side_modulation.h) last of all. A step flown without late commands
// (select_or_hold) with none usable flies the last command again.

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "components/arbiter/handover_blend.h"
#include "components/arbiter/side_modulation.h"
#include "components/guidance/arbiter_settings.h"
#include "sim/signals.h"
#include "sim/vehicle_config.h"

namespace hydestoc {

/// The guidance commands of one step, by source name; a source that sent
/// nothing is absent.
using GuidanceCommands = std::map<std::string, ActuatorCommand>;

struct Selection {
  std::optional<ActuatorCommand> command;  ///< none: a rig fault
  std::string source;                      ///< the source used
  bool fell_back = false;
  double fs_commanded = 0.0;  ///< the side command before modulation
};

/// Copyable.
class Arbiter {
 public:
  Arbiter(const ArbiterSettings& settings, const VehicleConfig& vehicle);

  /// A new episode: settings back to the configured ones, latch and
  /// counters cleared.
  void reset();
  void apply(const ArbiterChange& change);
  Selection select(const Measurement& m, const GuidanceCommands& commands);
  /// select() for a step flown without late commands (the overrun policy
  /// hold): where no source is usable, the last command flown is flown
  /// again, a counted fallback; with none flown yet, a rig fault.
  Selection select_or_hold(const Measurement& m, const GuidanceCommands& commands);

  const ArbiterSettings& settings() const { return settings_; }
  std::int64_t fallbacks() const { return fallbacks_; }

 private:
  ActuatorCommand clamp(const ActuatorCommand& c) const;

  ArbiterSettings configured_;
  ArbiterSettings settings_;
  std::array<double, 2> foot_m_;
  double nozzle_max_rad_;
  bool latched_ = false;
  HandoverBlend blend_;
  SideThrusterModulator modulator_;
  std::int64_t fallbacks_ = 0;
  Selection last_;  ///< the last step's, for select_or_hold()
};

}  // namespace hydestoc
