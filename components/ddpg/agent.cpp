#include "components/ddpg/agent.h"

namespace hydestoc {
namespace {

std::vector<int> layer_sizes(int in, const std::vector<int>& hidden, int out) {
  std::vector<int> sizes{in};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(out);
  return sizes;
}

std::vector<Activation> with_output(std::vector<Activation> hidden, Activation out) {
  hidden.push_back(out);
  return hidden;
}

}  // namespace

DdpgAgent::DdpgAgent(int state_size, int action_size, const DdpgSettings& s, Rng& rng)
    : settings_(s),
      state_size_(state_size),
      action_size_(action_size),
      actor_(layer_sizes(state_size, s.actor_hidden, action_size),
             with_output(s.actor_activations, Activation::kTanh), rng, s.final_init),
      critic_(layer_sizes(state_size + action_size, s.critic_hidden, 1),
              with_output(s.critic_activations, Activation::kIdentity), rng, s.final_init),
      actor_target_(actor_),
      critic_target_(critic_),
      actor_adam_(actor_, AdamSettings{s.actor_learning_rate}),
      critic_adam_(critic_, AdamSettings{s.critic_learning_rate}),
      critic_input_(state_size + action_size, s.batch),
      target_input_(state_size + action_size, s.batch),
      target_q_(1, s.batch),
      dl_dq_(1, s.batch),
      dl_da_(action_size, s.batch) {}

DdpgUpdate DdpgAgent::update(const ReplayBuffer::Batch& b) {
  const float batch = static_cast<float>(b.states.cols());
  const float gamma = static_cast<float>(settings_.gamma);
  DdpgUpdate out;

  // TD targets from the target networks.
  target_input_.topRows(state_size_) = b.next_states;
  target_input_.bottomRows(action_size_) = actor_target_.forward(b.next_states);
  target_q_.noalias() =
      b.rewards +
      gamma * (1.0f - b.dones.array()).matrix().cwiseProduct(critic_target_.forward(target_input_));

  // Critic: one step on the mean squared TD error.
  critic_input_.topRows(state_size_) = b.states;
  critic_input_.bottomRows(action_size_) = b.actions;
  const Matrix& q = critic_.forward(critic_input_);
  out.mean_q = q.mean();
  dl_dq_ = q - target_q_;
  out.critic_loss = dl_dq_.squaredNorm() / batch;
  if (settings_.huber_delta > 0.0) {
    const float delta = static_cast<float>(settings_.huber_delta);
    dl_dq_ = dl_dq_.cwiseMax(-delta).cwiseMin(delta);
  }
  dl_dq_ *= 2.0f / batch;
  critic_.zero_gradients();
  critic_.backward(dl_dq_);
  critic_adam_.step(critic_);

  // Actor: the deterministic policy gradient through the updated critic.
  critic_input_.bottomRows(action_size_) = actor_.forward(b.states);
  out.actor_loss = -critic_.forward(critic_input_).mean();
  dl_dq_.setConstant(-1.0f / batch);
  dl_da_ = critic_.backward(dl_dq_).bottomRows(action_size_);
  critic_.zero_gradients();  // the critic is not trained on the actor's loss
  actor_.zero_gradients();
  actor_.backward(dl_da_);
  actor_adam_.step(actor_);

  soft_update(actor_target_, actor_, settings_.tau);
  soft_update(critic_target_, critic_, settings_.tau);
  return out;
}

}  // namespace hydestoc
