#include "components/ddpg/agent.h"

#include <algorithm>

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

Mlp<float> twin_of(int state_size, int action_size, const DdpgSettings& s, Rng& rng) {
  if (!s.twin_critics)
    return {};
  return Mlp<float>(layer_sizes(state_size + action_size, s.critic_hidden, 1),
                    with_output(s.critic_activations, Activation::kIdentity), rng, s.final_init);
}

}  // namespace

DdpgSettings td3(DdpgSettings s) {
  s.twin_critics = true;
  s.policy_delay = 2;
  s.target_noise = 0.2;
  s.target_noise_clip = 0.5;
  return s;
}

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
      twin_(twin_of(state_size, action_size, s, rng)),
      twin_target_(twin_),
      twin_adam_(twin_, AdamSettings{s.critic_learning_rate}),
      smoothing_(s.twin_critics ? rng.next() : 0),
      critic_input_(state_size + action_size, s.batch),
      target_input_(state_size + action_size, s.batch),
      target_q_(1, s.batch),
      twin_q_(1, s.batch),
      dl_dq_(1, s.batch),
      dl_da_(action_size, s.batch),
      noise_(action_size, s.batch) {}

std::vector<Mlp<float>*> DdpgAgent::networks() {
  std::vector<Mlp<float>*> n{&actor_, &critic_, &actor_target_, &critic_target_};
  if (settings_.twin_critics) {
    n.push_back(&twin_);
    n.push_back(&twin_target_);
  }
  return n;
}

std::vector<Adam<float>*> DdpgAgent::optimisers() {
  std::vector<Adam<float>*> a{&actor_adam_, &critic_adam_};
  if (settings_.twin_critics)
    a.push_back(&twin_adam_);
  return a;
}

void DdpgAgent::restore(std::uint64_t updates, const Rng::State& noise) {
  updates_ = updates;
  smoothing_ = Rng::from_state(noise);
}

void DdpgAgent::critic_step(Mlp<float>& critic, Adam<float>& adam, DdpgUpdate& out) {
  const float batch = static_cast<float>(critic_input_.cols());
  const Matrix& q = critic.forward(critic_input_);
  out.mean_q = q.mean();
  dl_dq_ = q - target_q_;
  out.critic_loss = dl_dq_.squaredNorm() / batch;
  if (settings_.huber_delta > 0.0) {
    const float delta = static_cast<float>(settings_.huber_delta);
    dl_dq_ = dl_dq_.cwiseMax(-delta).cwiseMin(delta);
  }
  dl_dq_ *= 2.0f / batch;
  critic.backward(dl_dq_);
  adam.step(critic);
}

DdpgUpdate DdpgAgent::update(const ReplayBuffer::Batch& b) {
  const float batch = static_cast<float>(b.states.cols());
  const float gamma = static_cast<float>(settings_.gamma);
  DdpgUpdate out;

  // TD targets from the target networks (TD3: the smoothed target action,
  // the smaller of the twin targets).
  target_input_.topRows(state_size_) = b.next_states;
  target_input_.bottomRows(action_size_) = actor_target_.forward(b.next_states);
  if (settings_.twin_critics) {
    const double clip = settings_.target_noise_clip;
    for (Eigen::Index i = 0; i < noise_.size(); ++i)
      noise_.data()[i] =
          float(std::clamp(settings_.target_noise * smoothing_.normal(), -clip, clip));
    target_input_.bottomRows(action_size_) =
        (target_input_.bottomRows(action_size_) + noise_).cwiseMax(-1.0f).cwiseMin(1.0f);
    twin_q_ = twin_target_.forward(target_input_);
    target_q_ = critic_target_.forward(target_input_).cwiseMin(twin_q_);
  } else {
    target_q_ = critic_target_.forward(target_input_);
  }
  target_q_ = b.rewards + gamma * (1.0f - b.dones.array()).matrix().cwiseProduct(target_q_);

  // Critics: one step each on the TD error.
  critic_input_.topRows(state_size_) = b.states;
  critic_input_.bottomRows(action_size_) = b.actions;
  if (settings_.twin_critics) {
    DdpgUpdate twin;
    critic_step(twin_, twin_adam_, twin);
  }
  critic_step(critic_, critic_adam_, out);
  if (++updates_ % std::uint64_t(settings_.policy_delay) != 0)
    return out;

  // Actor: the deterministic policy gradient through the updated critic.
  critic_input_.bottomRows(action_size_) = actor_.forward(b.states);
  out.actor_loss = -critic_.forward(critic_input_).mean();
  dl_dq_.setConstant(-1.0f / batch);
  // Through the critic to its action inputs only: the critic is not trained
  // on the actor's loss, so its parameter gradients are not computed.
  dl_da_ = critic_.input_gradient(dl_dq_).bottomRows(action_size_);
  actor_.backward(dl_da_);
  actor_adam_.step(actor_);

  soft_update(actor_target_, actor_, settings_.tau);
  soft_update(critic_target_, critic_, settings_.tau);
  if (settings_.twin_critics)
    soft_update(twin_target_, twin_, settings_.tau);
  return out;
}

}  // namespace hydestoc
