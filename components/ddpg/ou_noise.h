#pragma once

// Ornstein-Uhlenbeck exploration noise, per action dimension:
//   x <- x + theta (mu - x) dt + sigma sqrt(dt) N(0, 1),
// whose stationary variance is sigma^2 dt / (1 - (1 - theta dt)^2)
// (sigma^2 / (2 theta) as dt -> 0).

#include <Eigen/Dense>

#include "sim/base/rng.h"

namespace hydestoc {

struct OuSettings {
  double theta = 0.15;
  double sigma = 0.2;
  double dt = 1.0;
  double mu = 0.0;
};

/// Copyable; draws from the Rng given to each sample() call.
class OuNoise {
 public:
  OuNoise(int size, const OuSettings& settings);
  void reset();
  const Eigen::VectorXf& sample(Rng& rng);
  /// The stationary variance of this process.
  double stationary_variance() const;
  /// The process's current value (for checkpoints).
  Eigen::VectorXf& state() { return x_; }

 private:
  OuSettings s_;
  Eigen::VectorXf x_;
};

/// The original rocket-lander agent's exploration (docs/learning.md): each action
/// a' = keep a + N(0, sigma^2), before clipping; keep 0.8, sigma 0.4 there.
struct ShrinkNoiseSettings {
  double keep = 0.8;
  double sigma = 0.4;
};

/// Applies it to `action` in place, drawing from `rng`.
void shrink_and_perturb(Eigen::VectorXf& action, const ShrinkNoiseSettings& settings, Rng& rng);

}  // namespace hydestoc
