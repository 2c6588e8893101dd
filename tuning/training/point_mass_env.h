#pragma once

// A 1-D point mass x'' = 2u (|u| <= 1, 20 steps per second) to bring to rest
// at the origin from x0 uniform in [-1, 1] within 5 s (100 steps); the reward
// is -(x^2 + 0.3 v^2) per step and the timeout is a truncation, not terminal.
// Success: |x| and |v| both under 0.1 at the end. Doing nothing (u = 0) rests
// only the starts within 0.1 of the origin (about 1 in 10). It is the small,
// fast task on which the trainer's learning is proved (the learning test and
// hydestoc-learncheck), apart from the vehicle.

#include "tuning/training/landing_env.h"

namespace hydestoc {

class PointMassEnv final : public TrainingEnvironment {
 public:
  Eigen::VectorXf reset(std::uint64_t base_seed, std::uint64_t index) override;
  EnvStep step(const Eigen::VectorXf& action) override;
  /// Fitness 1 - min(1, |x| + |v|).
  Score score() const override;

 private:
  Eigen::VectorXf features() const;
  double x_ = 0.0, v_ = 0.0;
  int k_ = 0;
};

}  // namespace hydestoc
