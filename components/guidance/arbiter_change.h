#pragma once

// A live change of the arbiter's settings, as an operator writes it, the
// clock schedules it and the wire carries it.

#include <optional>
#include <string>

#include "components/guidance/guidance_rule.h"

namespace hydestoc {

/// A live change: any of the rule, h_switch_m and TVC.
struct ArbiterChange {
  std::optional<GuidanceRule> rule;
  std::optional<double> h_switch_m;
  std::optional<bool> tvc;
};

/// Parses "rule=pid", "h_switch_m=5", "tvc=off", or several joined by '+'
/// ("rule=ddpg/mpc+h_switch_m=5"; the old keys mode= and h_switch= read
/// too); an unknown key or value is refused naming `what`.
ArbiterChange parse_change(const std::string& text, const std::string& what);
/// The change as parse_change() reads it back ("rule=pid+tvc=off").
std::string change_text(const ArbiterChange& change);
/// `earlier` then `later` as one change (what `later` sets wins).
ArbiterChange merged(ArbiterChange earlier, const ArbiterChange& later);

}  // namespace hydestoc
