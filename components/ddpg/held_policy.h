#pragma once

// A policy flown as it was trained: a new action at the control steps of its
// schedule (action_schedule.h: the episode's first step, then every
// action_repeat steps after the first hold; counted from the episode's
// start, the step the measurement carries), held in between. The trainer
// acts at the same steps (tuning/training/action_repeat.h), so a policy meets in
// flight the timing it learned; action_repeat 1 acts every step. A policy
// trained with the engine's pulses below its minimum flies its fe through
// the same pulse train as the trainer's environment, one pulse decision
// per control step.

#include <optional>

#include "components/ddpg/policy.h"
#include "sim/engine_pulses.h"

namespace hydestoc {

class HeldPolicy {
 public:
  HeldPolicy(Policy policy, const VehicleConfig& vehicle)
      : policy_(std::move(policy)), engine_(vehicle) {}

  /// Forgets the held action and the pulse train (an episode start).
  void reset() {
    held_.reset();
    engine_.reset();
  }
  /// The held action, or a new one at a step of the schedule (or when none
  /// is held: a source that joins mid-episode).
  ActuatorCommand command(const Measurement& m) {
    if (!held_ || policy_.schedule().acts_at(m.step))
      held_ = policy_.command(m);
    ActuatorCommand out = *held_;
    if (policy_.engine_pulses)
      out.fe = engine_.extended_command(out.fe);
    return out;
  }

 private:
  Policy policy_;
  EnginePulseTrain engine_;
  std::optional<ActuatorCommand> held_;
};

}  // namespace hydestoc
