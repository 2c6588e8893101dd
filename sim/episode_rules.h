#pragma once

// How an episode ends and how it is scored (docs/vehicle-model.md, "Episode outcomes").

#include <array>
#include <string>
#include <string_view>

namespace hydestoc {

/// Values come from the scenario file (config/scenarios.yaml).

/// The five binary terms of the potential-based fitness (method.md §2).
struct FitnessThresholds {
  double miss_m{};
  double td_vy_mps{};
  double td_vx_mps{};
  double td_tilt_rad{};
};

struct EpisodeRules {
  double timeout_s{};
  double rest_speed_mps{};
  double rest_omega_radps{};
  double rest_hold_s{};
  FitnessThresholds fitness;
};

enum class Outcome { kLanded, kLandedOffPad, kCrashed, kOutOfBounds, kTimeout, kRigFault };

inline constexpr std::array<Outcome, 6> kAllOutcomes{Outcome::kLanded,  Outcome::kLandedOffPad,
                                                     Outcome::kCrashed, Outcome::kOutOfBounds,
                                                     Outcome::kTimeout, Outcome::kRigFault};

/// The outcome's name everywhere: landed, landed_off_pad, crashed, ...
std::string_view outcome_name(Outcome outcome);

}  // namespace hydestoc
