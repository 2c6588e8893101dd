#include "components/ddpg/replay_buffer.h"

namespace hydestoc {

ReplayBuffer::ReplayBuffer(int state_size, int action_size, std::int64_t capacity)
    : capacity_(capacity),
      states_(state_size, capacity),
      actions_(action_size, capacity),
      rewards_(1, capacity),
      next_states_(state_size, capacity),
      dones_(1, capacity) {}

ReplayBuffer::Batch::Batch(int state_size, int action_size, int batch)
    : states(state_size, batch),
      actions(action_size, batch),
      rewards(1, batch),
      next_states(state_size, batch),
      dones(1, batch) {}

void ReplayBuffer::add(const Column& state, const Column& action, float reward,
                       const Column& next_state, bool done) {
  states_.col(next_) = state;
  actions_.col(next_) = action;
  rewards_(0, next_) = reward;
  next_states_.col(next_) = next_state;
  dones_(0, next_) = done ? 1.0f : 0.0f;
  next_ = (next_ + 1) % capacity_;
  if (size_ < capacity_)
    ++size_;
}

void ReplayBuffer::sample(Rng& rng, Batch& batch) const {
  for (Eigen::Index j = 0; j < batch.states.cols(); ++j) {
    const auto i = slot(static_cast<std::int64_t>(rng.next() % static_cast<std::uint64_t>(size_)));
    batch.states.col(j) = states_.col(i);
    batch.actions.col(j) = actions_.col(i);
    batch.rewards(0, j) = rewards_(0, i);
    batch.next_states.col(j) = next_states_.col(i);
    batch.dones(0, j) = dones_(0, i);
  }
}

ReplayBuffer::Transition ReplayBuffer::transition(std::int64_t i) const {
  const std::int64_t k = slot(i);
  return {states_.col(k), actions_.col(k), rewards_(0, k), next_states_.col(k),
          dones_(0, k) != 0.0f};
}

}  // namespace hydestoc
