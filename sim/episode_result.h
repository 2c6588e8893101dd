#pragma once

#include <cstdint>
#include <string>

#include "sim/episode_rules.h"

namespace hydestoc {

/// How one episode ended (DESIGN.md "Monte Carlo" defines every field).
struct EpisodeResult {
  Outcome outcome = Outcome::kTimeout;
  std::string reason;      ///< a short human explanation of the outcome
  std::int64_t steps = 0;  ///< control steps run
  double time_s = 0.0;     ///< time to rest when landed, else at the end
  double miss_m = 0.0;     ///< |x| of the body bottom at rest, or at the end
  bool touched_down = false;
  double td_vx_mps = 0.0;  ///< body-bottom velocity at the first foot contact
  double td_vy_mps = 0.0;
  double td_tilt_rad = 0.0;
  double max_tilt_rad = 0.0;
  double fuel_kg = 0.0;  ///< propellant used
  double fitness = 0.0;  ///< potential-based fitness, 0..5
};

}  // namespace hydestoc
