#pragma once

// Which guidance source flies: the arbiter's rule over named sources.
//   a single source ("pid", "ddpg", "mpc", ...): it flies every step;
//   an upper over a lower source ("UPPER/LOWER", e.g. "ddpg/mpc"): the upper
//   one above h_switch, the lower one at or below it; "hydestoc" is the
//   study's "ddpg/pid".
// A source the rule wants that sent no usable command falls back in a fixed
// order: the rule's other source, then "pid", then any other source there,
// by name. The rule names sources without knowing them: which sources there
// are is the registry (components/guidance/guidance_source.h) and, over
// DDS, the roster.

#include <string>
#include <vector>

namespace hydestoc {

inline constexpr const char* kPidSource = "pid";
inline constexpr const char* kDdpgSource = "ddpg";

struct GuidanceRule {
  std::string upper = kPidSource;  ///< flies above h_switch (always, with no lower)
  std::string lower;               ///< empty: a single source
  bool operator==(const GuidanceRule&) const = default;
};

/// "pid", "mpc", "hydestoc", "ddpg/mpc", ...
std::string rule_name(const GuidanceRule& rule);
/// Parses a rule name; a malformed one (a source name is at most 24
/// lower-case letters, digits, '-' and '_', a rule at most 32 characters, as
/// the wire holds them; two sources must differ) is refused naming `what`.
GuidanceRule parse_rule(const std::string& name, const std::string& what);
/// The sources the rule flies (upper, then lower).
std::vector<std::string> rule_sources(const GuidanceRule& rule);

}  // namespace hydestoc
