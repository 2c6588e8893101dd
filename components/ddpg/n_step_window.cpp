#include "components/ddpg/n_step_window.h"

#include <stdexcept>

namespace hydestoc {

NStepWindow::NStepWindow(int state_size, int action_size, int n, double gamma)
    : n_(n), gamma_(gamma) {
  if (n < 1)
    throw std::invalid_argument("NStepWindow: n must be at least 1");
  states_.resize(state_size, n);
  actions_.resize(action_size, n);
  rewards_.resize(static_cast<std::size_t>(n));
}

void NStepWindow::emit_oldest(const ReplayBuffer::Column& next_state, bool done,
                              ReplayBuffer& replay) {
  // The first reward as it is, not added to 0 (which would turn -0.0 into
  // +0.0), so that n = 1 stores exactly the one-step reward.
  double ret = rewards_[static_cast<std::size_t>(first_)];
  double discount = gamma_;
  for (int i = 1; i < held_; ++i) {
    ret += discount * rewards_[static_cast<std::size_t>(slot(i))];
    discount *= gamma_;
  }
  replay.add(states_.col(first_), actions_.col(first_), static_cast<float>(ret), next_state, done);
  first_ = slot(1);
  --held_;
}

void NStepWindow::add(const ReplayBuffer::Column& state, const ReplayBuffer::Column& action,
                      double reward, const ReplayBuffer::Column& next_state, bool terminal,
                      bool truncated, ReplayBuffer& replay) {
  const int last = slot(held_);
  states_.col(last) = state;
  actions_.col(last) = action;
  rewards_[static_cast<std::size_t>(last)] = reward;
  ++held_;
  if (terminal) {
    while (held_ > 0)
      emit_oldest(next_state, true, replay);
    return;
  }
  if (held_ == n_)
    emit_oldest(next_state, false, replay);
  if (truncated)
    held_ = 0;
}

}  // namespace hydestoc
