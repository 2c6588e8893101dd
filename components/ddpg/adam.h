#pragma once

// Adam (Kingma & Ba 2015) over the parameters of one network:
//   m <- b1 m + (1 - b1) g,  v <- b2 v + (1 - b2) g^2,
//   p <- p - lr * (m / (1 - b1^t)) / (sqrt(v / (1 - b2^t)) + eps).
// Moments live beside the network's layers, sized once.

#include <cstdint>
#include <vector>

#include "components/ddpg/mlp.h"

namespace hydestoc {

struct AdamSettings {
  double learning_rate = 1e-3;
  double beta1 = 0.9;
  double beta2 = 0.999;
  double epsilon = 1e-8;
};

/// Copyable; bound to the shape of the network given at construction.
template <typename Scalar>
class Adam {
 public:
  Adam(const Mlp<Scalar>& network, const AdamSettings& settings);
  /// One step with the network's gradients (of its last backward()).
  void step(Mlp<Scalar>& network);
  std::int64_t steps() const { return t_; }

  /// The moments and step count, for checkpoints.
  std::vector<typename Mlp<Scalar>::Layer>& first_moments() { return m_; }
  std::vector<typename Mlp<Scalar>::Layer>& second_moments() { return v_; }
  void set_steps(std::int64_t t) { t_ = t; }

 private:
  AdamSettings s_;
  std::vector<typename Mlp<Scalar>::Layer> m_, v_;
  std::int64_t t_ = 0;
};

extern template class Adam<float>;
extern template class Adam<double>;

}  // namespace hydestoc
