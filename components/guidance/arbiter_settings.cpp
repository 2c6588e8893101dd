#include "components/guidance/arbiter_settings.h"

#include <fmt/format.h>

#include "sim/base/input_error.h"

namespace hydestoc {

std::string_view side_modulation_name(SideModulation modulation) {
  return modulation == SideModulation::kSigmaDelta ? "sigma-delta" : "off";
}

SideModulation parse_side_modulation(const std::string& name, const std::string& what) {
  for (SideModulation m : {SideModulation::kOff, SideModulation::kSigmaDelta}) {
    if (name == side_modulation_name(m))
      return m;
  }
  throw InputError(fmt::format("{}: expected off or sigma-delta, got '{}'", what, name));
}

ArbiterSettings changed(ArbiterSettings s, const ArbiterChange& change) {
  if (change.rule)
    s.rule = *change.rule;
  if (change.h_switch_m)
    s.h_switch_m = *change.h_switch_m;
  if (change.tvc)
    s.tvc = *change.tvc;
  return s;
}

}  // namespace hydestoc
