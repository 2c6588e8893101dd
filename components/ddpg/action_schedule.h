#pragma once

// When a policy flown with held actions decides: at the episode's first
// control step, then after `first_hold` steps, then every `repeat` steps.
// first_hold 0 stands for `repeat` (every multiple of it, as before
// version 5 of the policy file). The start's kick lands during step 0, so a
// first action taken at rest and held for 4 steps brakes 3 steps late
// (docs/learning.md, "Action repeat and the first hold"); first_hold 1
// decides again on the first state that moves. The trainer
// (tuning/training/action_repeat.h) and the guidance
// (held_policy.h) fly the same schedule.

#include <cstdint>

namespace hydestoc {

struct ActionSchedule {
  int repeat = 1;
  int first_hold = 0;  ///< 0: repeat

  int first_hold_steps() const { return first_hold == 0 ? repeat : first_hold; }
  /// Whether a new action is taken at control step `step` of an episode.
  bool acts_at(std::int64_t step) const {
    const int first = first_hold_steps();
    return step == 0 || (step >= first && (step - first) % repeat == 0);
  }
  /// The decisions in an episode of `steps` control steps.
  std::int64_t decisions(std::int64_t steps) const {
    const int first = first_hold_steps();
    return steps <= first ? 1 : 1 + (steps - first + repeat - 1) / repeat;
  }
};

}  // namespace hydestoc
