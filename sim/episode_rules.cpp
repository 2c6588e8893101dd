#include "sim/episode_rules.h"

namespace hydestoc {

std::string_view outcome_name(Outcome outcome) {
  switch (outcome) {
    case Outcome::kLanded:
      return "landed";
    case Outcome::kLandedOffPad:
      return "landed_off_pad";
    case Outcome::kCrashed:
      return "crashed";
    case Outcome::kOutOfBounds:
      return "out_of_bounds";
    case Outcome::kTimeout:
      return "timeout";
    case Outcome::kRigFault:
      return "rig_fault";
  }
  return "unknown";
}

}  // namespace hydestoc
