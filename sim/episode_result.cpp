#include "sim/episode_result.h"

namespace hydestoc {

FailurePhase failure_phase(const EpisodeResult& r) {
  if (r.outcome == Outcome::kLanded)
    return FailurePhase::kNone;
  if (!r.touched_down)
    return FailurePhase::kInFlight;
  if (r.outcome == Outcome::kLandedOffPad || r.time_s - r.td_time_s <= kTouchdownWindowS)
    return FailurePhase::kAtTouchdown;
  return FailurePhase::kAfterTouchdown;
}

std::string_view failure_phase_name(FailurePhase phase) {
  switch (phase) {
    case FailurePhase::kNone:
      return "-";
    case FailurePhase::kInFlight:
      return "in_flight";
    case FailurePhase::kAtTouchdown:
      return "at_touchdown";
    case FailurePhase::kAfterTouchdown:
      return "after_touchdown";
  }
  return "unknown";
}

}  // namespace hydestoc
