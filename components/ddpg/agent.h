#pragma once

// The DDPG agent (Lillicrap et al. 2016): an actor mu(s) with tanh outputs
// in [-1, 1] and a critic Q(s, a) with the action at its input, their
// target copies, and one update per call:
//   y = r + gamma (1 - done) Q'(s', mu'(s'))
//   critic: minimise mean (Q(s, a) - y)^2
//   actor:  ascend mean Q(s, mu(s)), i.e. dL/dmu = -dQ/da / B through the critic
//   targets: theta' <- tau theta + (1 - tau) theta'
// in float32 with Adam. Every buffer is sized at construction for the batch
// size, so update() allocates nothing.

#include <Eigen/Dense>
#include <vector>

#include "components/ddpg/adam.h"
#include "components/ddpg/mlp.h"
#include "components/ddpg/replay_buffer.h"

namespace hydestoc {

struct DdpgSettings {
  std::vector<int> actor_hidden{64, 64};
  std::vector<Activation> actor_activations{Activation::kRelu, Activation::kRelu};
  std::vector<int> critic_hidden{64, 64};
  std::vector<Activation> critic_activations{Activation::kRelu, Activation::kRelu};
  double actor_learning_rate = 1e-4;
  double critic_learning_rate = 1e-3;
  double gamma = 0.99;
  double tau = 0.001;
  int batch = 64;
  double final_init = 3e-3;
  /// The critic's TD errors beyond +-huber_delta count linearly (a Huber
  /// loss, so one large error cannot throw the critic); 0 is the squared loss.
  double huber_delta = 1.0;
};

struct DdpgUpdate {
  float critic_loss = 0.0f;  ///< mean squared TD error (whatever the loss trained)
  float actor_loss = 0.0f;   ///< -mean Q(s, mu(s))
  float mean_q = 0.0f;       ///< mean Q(s, a) of the batch
};

/// Copyable (a copy is an independent agent).
class DdpgAgent {
 public:
  using Matrix = Eigen::MatrixXf;

  DdpgAgent(int state_size, int action_size, const DdpgSettings& settings, Rng& init_rng);

  /// Actions in [-1, 1] for states as columns.
  const Matrix& act(const Matrix& states) { return actor_.forward(states); }
  DdpgUpdate update(const ReplayBuffer::Batch& batch);

  Mlp<float>& actor() { return actor_; }
  Mlp<float>& critic() { return critic_; }
  Mlp<float>& actor_target() { return actor_target_; }
  Mlp<float>& critic_target() { return critic_target_; }
  Adam<float>& actor_adam() { return actor_adam_; }
  Adam<float>& critic_adam() { return critic_adam_; }
  const DdpgSettings& settings() const { return settings_; }

 private:
  DdpgSettings settings_;
  int state_size_, action_size_;
  Mlp<float> actor_, critic_, actor_target_, critic_target_;
  Adam<float> actor_adam_, critic_adam_;
  Matrix critic_input_, target_input_, target_q_, dl_dq_, dl_da_;
};

}  // namespace hydestoc
