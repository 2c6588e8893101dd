#pragma once

// The wind component: the sum of a wind's parts (scenario.h), each step.
//   constant:       (fx, fy);
//   epsilon_greedy: a force of magnitude M = force * U(scale) along +-x (a
//                   fair sign) or along an angle U(0, 2 pi) in the x-y
//                   plane, drawn at the start and re-drawn with probability
//                   epsilon each step;
//   gusts:          with probability p a one-step horizontal force
//                   U(-h, h), and independently a downward U(0, d).
// Every part blows only while no foot touches, as the original's
// disturbances do, unless it is marked on_ground (constant, epsilon_greedy).
// Draws come from its stream (the episode plan's "wind"); the
// epsilon-greedy re-draw is decided every step, airborne or not, so the
// stream does not depend on when the feet touch.

#include <cstdint>
#include <vector>

#include "sim/base/rng.h"
#include "sim/scenario.h"
#include "sim/signals.h"

namespace hydestoc {

/// Copyable.
class Wind {
 public:
  void reset(const WindSpec& spec, std::uint64_t stream);
  /// Resets to the episode plan's wind and stream (both rigs start so).
  void reset(const Scenario& plan) { reset(plan.wind, plan.streams.wind); }
  WindForce force(const VehicleState& state);
  const std::string& name() const { return spec_.name; }

 private:
  struct Force2 {
    double fx_n = 0.0, fy_n = 0.0;
  };
  Force2 draw_greedy(const WindComponentSpec& part);

  WindSpec spec_;
  std::vector<Force2> greedy_;  ///< the epsilon-greedy parts' current force
  Rng rng_{0};
};

}  // namespace hydestoc
