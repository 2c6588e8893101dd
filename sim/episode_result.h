#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "sim/episode_rules.h"

namespace hydestoc {

/// How one episode ended (docs/vehicle-model.md, "Episode outcomes", defines every field).
struct EpisodeResult {
  Outcome outcome = Outcome::kTimeout;
  std::string reason;      ///< a short human explanation of the outcome
  std::int64_t steps = 0;  ///< control steps run
  double time_s = 0.0;     ///< time to rest when landed, else at the end
  double miss_m = 0.0;     ///< |x| of the body bottom at rest, or at the end
  bool touched_down = false;
  double td_time_s = 0.0;  ///< the first foot contact's time (if touched_down)
  double td_vx_mps = 0.0;  ///< body-bottom velocity at the first foot contact
  double td_vy_mps = 0.0;
  double td_tilt_rad = 0.0;
  double max_tilt_rad = 0.0;
  double fuel_kg = 0.0;  ///< propellant used
  double fitness = 0.0;  ///< potential-based fitness, 0..5
};

/// When a failed episode went wrong: in flight (no foot ever touched), at
/// touchdown (within kTouchdownWindowS of the first contact, or at rest off
/// the pad) or after touchdown (a tip-over, or no rest, on the ground).
enum class FailurePhase { kNone, kInFlight, kAtTouchdown, kAfterTouchdown };
inline constexpr double kTouchdownWindowS = 0.1;
inline constexpr std::array<FailurePhase, 3> kFailurePhases{
    FailurePhase::kInFlight, FailurePhase::kAtTouchdown, FailurePhase::kAfterTouchdown};

/// kNone for a landing on the pad.
FailurePhase failure_phase(const EpisodeResult& result);
/// "-", "in_flight", "at_touchdown", "after_touchdown".
std::string_view failure_phase_name(FailurePhase phase);

}  // namespace hydestoc
