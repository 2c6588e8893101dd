#include "tuning/training/point_mass_env.h"

#include <algorithm>
#include <cmath>

#include "components/ddpg/policy.h"
#include "sim/base/rng.h"

namespace hydestoc {
namespace {
constexpr double kDt = 0.05;
constexpr int kSteps = 100;
constexpr double kRest = 0.1;
}  // namespace

Eigen::VectorXf PointMassEnv::reset(std::uint64_t base_seed, std::uint64_t index) {
  Rng rng(episode_seed(base_seed, index));
  x_ = rng.uniform(-1.0, 1.0);
  v_ = 0.0;
  k_ = 0;
  return features();
}

EnvStep PointMassEnv::step(const Eigen::VectorXf& action) {
  const double u = std::clamp(static_cast<double>(action[0]), -1.0, 1.0);
  v_ += 2.0 * u * kDt;
  x_ += v_ * kDt;
  ++k_;
  EnvStep out;
  out.features = features();
  out.reward = -(x_ * x_ + 0.3 * v_ * v_);
  out.done = k_ == kSteps;
  return out;
}

TrainingEnvironment::Score PointMassEnv::score() const {
  const bool rest = std::abs(x_) < kRest && std::abs(v_) < kRest;
  return {1.0 - std::min(1.0, std::abs(x_) + std::abs(v_)), rest, rest ? "rest" : "moving"};
}

Eigen::VectorXf PointMassEnv::features() const {
  Eigen::VectorXf f = Eigen::VectorXf::Zero(kPolicyStateSize);
  f[0] = static_cast<float>(x_);
  f[1] = static_cast<float>(v_);
  return f;
}

}  // namespace hydestoc
