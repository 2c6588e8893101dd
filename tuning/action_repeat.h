#pragma once

// An environment whose every action is flown for `repeat` steps of another
// (a zero-order hold), their rewards summed: the agent decides at
// 60/repeat Hz. At 60 Hz a 20 m descent is some 300 decisions, and a reward
// at touchdown reaches the braking that earned it through hundreds of
// bootstraps; held for 4 steps it is a quarter as many. The hold starts at
// the episode's first step, as HeldPolicy flies it (components/ddpg/held_policy.h).

#include "tuning/landing_env.h"

namespace hydestoc {

class ActionRepeat final : public TrainingEnvironment {
 public:
  /// `inner` outlives this; `repeat` at least 1.
  ActionRepeat(TrainingEnvironment& inner, int repeat) : inner_(inner), repeat_(repeat) {}

  Eigen::VectorXf reset(std::uint64_t base_seed, std::uint64_t index) override {
    return inner_.reset(base_seed, index);
  }
  /// Up to `repeat` steps of `inner`, fewer if the episode ends; the last
  /// step's features and ending, the steps' rewards summed.
  EnvStep step(const Eigen::VectorXf& action) override {
    EnvStep last;
    double reward = 0.0;
    for (int i = 0; i < repeat_ && !last.done; ++i) {
      last = inner_.step(action);
      reward += last.reward;
    }
    last.reward = reward;
    return last;
  }
  Score score() const override { return inner_.score(); }

 private:
  TrainingEnvironment& inner_;
  int repeat_;
};

}  // namespace hydestoc
