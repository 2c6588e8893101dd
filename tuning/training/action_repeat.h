#pragma once

// An environment whose every action is flown for `repeat` steps of another
// (a zero-order hold), their rewards summed: the agent decides at
// 60/repeat Hz. At 60 Hz a 20 m descent is some 300 decisions, and a reward
// at touchdown reaches the braking that earned it through hundreds of
// bootstraps; held for 4 steps it is a quarter as many. The holds follow
// the policy's schedule from the episode's first step (the first one
// perhaps shorter: components/ddpg/action_schedule.h), as HeldPolicy flies
// it (components/ddpg/held_policy.h).

#include "components/ddpg/action_schedule.h"
#include "tuning/training/landing_env.h"

namespace hydestoc {

class ActionRepeat final : public TrainingEnvironment {
 public:
  /// `inner` outlives this; the schedule's repeat at least 1.
  ActionRepeat(TrainingEnvironment& inner, ActionSchedule schedule)
      : inner_(inner), schedule_(schedule) {}

  Eigen::VectorXf reset(std::uint64_t base_seed, std::uint64_t index) override {
    steps_ = 0;
    return inner_.reset(base_seed, index);
  }
  /// The steps of `inner` up to the schedule's next decision, fewer if the
  /// episode ends; the last step's features and ending, the rewards summed.
  EnvStep step(const Eigen::VectorXf& action) override {
    EnvStep last;
    double reward = 0.0;
    do {
      last = inner_.step(action);
      reward += last.reward;
      ++steps_;
    } while (!last.done && !schedule_.acts_at(steps_));
    last.reward = reward;
    return last;
  }
  Score score() const override { return inner_.score(); }

 private:
  TrainingEnvironment& inner_;
  ActionSchedule schedule_;
  std::int64_t steps_ = 0;  ///< of `inner` since the reset
};

}  // namespace hydestoc
