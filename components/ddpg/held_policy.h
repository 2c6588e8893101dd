#pragma once

// A policy flown as it was trained: a new action at every control step that
// is a multiple of its action_repeat (counted from the episode's start, the
// step the measurement carries), held in between. The trainer acts at the
// same steps (tuning/action_repeat.h), so a policy meets in flight the
// timing it learned; action_repeat 1 acts every step.

#include <optional>

#include "components/ddpg/policy.h"

namespace hydestoc {

class HeldPolicy {
 public:
  explicit HeldPolicy(Policy policy) : policy_(std::move(policy)) {}

  /// Forgets the held action (an episode start).
  void reset() { held_.reset(); }
  /// The held action, or a new one at a multiple of action_repeat (or when
  /// none is held: a source that joins mid-episode).
  ActuatorCommand command(const Measurement& m) {
    if (!held_ || m.step % policy_.action_repeat == 0)
      held_ = policy_.command(m);
    return *held_;
  }

 private:
  Policy policy_;
  std::optional<ActuatorCommand> held_;
};

}  // namespace hydestoc
