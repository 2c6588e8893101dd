#pragma once

#include "sim/episode_result.h"
#include "sim/episode_rules.h"

namespace hydestoc {

/// The potential-based fitness of method.md §2: five binary terms on an
/// episode's end, so a perfect landing scores 5. (1) at rest on the pad;
/// (2) |miss| within threshold; (3)-(5) touched down with |td_vy|, |td_vx|
/// and |tilt at touchdown| within thresholds (0 each without a touchdown).
double potential_fitness(const EpisodeResult& result, const FitnessThresholds& thresholds);

}  // namespace hydestoc
