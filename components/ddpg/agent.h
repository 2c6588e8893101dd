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
//
// With twin_critics it is TD3 (Fujimoto et al. 2018): a second critic, the
// TD target from the smaller of the two target critics, the target action
// smoothed by clipped Gaussian noise (target_noise, target_noise_clip) and the
// actor and the targets updated every policy_delay-th update only. Its
// noise draws from a stream seeded at construction; without twin_critics
// nothing is drawn and the agent is DDPG, bit for bit.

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
  bool twin_critics = false;
  int policy_delay = 1;
  double target_noise = 0.0;
  double target_noise_clip = 0.0;
};

/// TD3's settings on top of `s`: twin critics, policy delay 2, target noise
/// 0.2 clipped at 0.5 (the TD3 paper's, on actions in [-1, 1]).
DdpgSettings td3(DdpgSettings s);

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

  /// Every network and optimiser, the twin's too: what a checkpoint holds.
  std::vector<Mlp<float>*> networks();
  std::vector<Adam<float>*> optimisers();
  /// The update count and the smoothing noise's stream (TD3 only).
  std::uint64_t updates() const { return updates_; }
  Rng::State noise_state() const { return smoothing_.state(); }
  void restore(std::uint64_t updates, const Rng::State& noise);

 private:
  void critic_step(Mlp<float>& critic, Adam<float>& adam, DdpgUpdate& out);

  DdpgSettings settings_;
  int state_size_, action_size_;
  Mlp<float> actor_, critic_, actor_target_, critic_target_;
  Adam<float> actor_adam_, critic_adam_;
  // TD3's twin: empty networks unless twin_critics.
  Mlp<float> twin_, twin_target_;
  Adam<float> twin_adam_;
  Rng smoothing_;
  std::uint64_t updates_ = 0;
  Matrix critic_input_, target_input_, target_q_, twin_q_, dl_dq_, dl_da_, noise_;
};

}  // namespace hydestoc
