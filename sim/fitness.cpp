#include "sim/fitness.h"

#include <cmath>

namespace hydestoc {

double potential_fitness(const EpisodeResult& r, const FitnessThresholds& t) {
  double score = 0.0;
  if (r.outcome == Outcome::kLanded)
    score += 1.0;
  if (r.outcome != Outcome::kRigFault && r.miss_m <= t.miss_m)
    score += 1.0;
  if (r.touched_down) {
    if (std::abs(r.td_vy_mps) <= t.td_vy_mps)
      score += 1.0;
    if (std::abs(r.td_vx_mps) <= t.td_vx_mps)
      score += 1.0;
    if (std::abs(r.td_tilt_rad) <= t.td_tilt_rad)
      score += 1.0;
  }
  return score;
}

}  // namespace hydestoc
