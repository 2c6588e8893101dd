#include "components/ddpg/ou_noise.h"

#include <cmath>

namespace hydestoc {

OuNoise::OuNoise(int size, const OuSettings& settings) : s_(settings), x_(size) {
  reset();
}

void OuNoise::reset() {
  x_.setConstant(static_cast<float>(s_.mu));
}

const Eigen::VectorXf& OuNoise::sample(Rng& rng) {
  const double scale = s_.sigma * std::sqrt(s_.dt);
  for (Eigen::Index i = 0; i < x_.size(); ++i) {
    const double x = x_[i];
    x_[i] = static_cast<float>(x + s_.theta * (s_.mu - x) * s_.dt + scale * rng.normal());
  }
  return x_;
}

double OuNoise::stationary_variance() const {
  const double keep = 1.0 - s_.theta * s_.dt;
  return s_.sigma * s_.sigma * s_.dt / (1.0 - keep * keep);
}

void shrink_and_perturb(Eigen::VectorXf& action, const ShrinkNoiseSettings& s, Rng& rng) {
  for (Eigen::Index i = 0; i < action.size(); ++i)
    action[i] = static_cast<float>(s.keep * action[i] + s.sigma * rng.normal());
}

}  // namespace hydestoc
