#pragma once

// The wind component: the sum of a wind's parts (scenario.h), each step.
//   constant:       (fx, fy) always;
//   epsilon_greedy: a horizontal force of sign S and magnitude M, both drawn
//                   at the start and re-drawn together with probability
//                   epsilon each step, M = force * U(scale);
//   gusts:          while airborne, with probability p a one-step horizontal
//                   force U(-h, h), and independently a downward U(0, d).
// Draws come from the stream "wind" of the episode's seed.

#include <cstdint>
#include <vector>

#include "sim/base/rng.h"
#include "sim/scenario.h"
#include "sim/signals.h"

namespace hydestoc {

/// Copyable.
class Wind {
 public:
  void reset(const WindSpec& spec, std::uint64_t episode_seed);
  WindForce force(const VehicleState& state);
  const std::string& name() const { return spec_.name; }

 private:
  double draw_greedy(const WindComponentSpec& part);

  WindSpec spec_;
  std::vector<double> greedy_fx_n_;  ///< the epsilon-greedy parts' current force
  Rng rng_{0};
};

}  // namespace hydestoc
