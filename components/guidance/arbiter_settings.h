#pragma once

// What the arbiter is configured with for an episode: its rule, the
// switching altitude, TVC, the latch, the blended handover and the side
// thrusters' modulation. A value type, so that the campaign options, the
// episode-start message and the arbiter share one definition.

#include <string>
#include <string_view>

#include "components/guidance/arbiter_change.h"
#include "components/guidance/guidance_rule.h"

namespace hydestoc {

/// How side commands inside the thrusters' dead band are flown
/// (components/arbiter/side_modulation.h).
enum class SideModulation { kOff, kSigmaDelta };

/// "off", "sigma-delta".
std::string_view side_modulation_name(SideModulation modulation);
/// Parses a modulation name; an unknown one is refused naming `what`.
SideModulation parse_side_modulation(const std::string& name, const std::string& what);

struct ArbiterSettings {
  GuidanceRule rule;
  double h_switch_m = 8.0;
  bool tvc = true;
  bool latch = false;
  int blend_steps = 0;  ///< bumpless handover over this many steps (handover_blend.h)
  SideModulation side_modulation = SideModulation::kOff;
};

/// `settings` with `change` applied.
ArbiterSettings changed(ArbiterSettings settings, const ArbiterChange& change);

}  // namespace hydestoc
