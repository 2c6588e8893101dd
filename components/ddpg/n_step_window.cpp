#include "components/ddpg/n_step_window.h"

#include <iterator>
#include <stdexcept>

namespace hydestoc {

NStepWindow::NStepWindow(int n, double gamma) : n_(n), gamma_(gamma) {
  if (n < 1)
    throw std::invalid_argument("NStepWindow: n must be at least 1");
}

void NStepWindow::emit_front(const Eigen::VectorXf& next_state, bool done, ReplayBuffer& replay) {
  // The first reward as it is, not added to 0 (which would turn -0.0 into
  // +0.0), so that n = 1 stores exactly the one-step reward.
  double ret = steps_.front().reward;
  double discount = gamma_;
  for (auto s = std::next(steps_.begin()); s != steps_.end(); ++s) {
    ret += discount * s->reward;
    discount *= gamma_;
  }
  replay.add(steps_.front().state, steps_.front().action, static_cast<float>(ret), next_state,
             done);
  steps_.pop_front();
}

void NStepWindow::add(const Eigen::VectorXf& state, const Eigen::VectorXf& action, double reward,
                      const Eigen::VectorXf& next_state, bool terminal, bool truncated,
                      ReplayBuffer& replay) {
  steps_.push_back({state, action, reward});
  if (terminal) {
    while (!steps_.empty())
      emit_front(next_state, true, replay);
    return;
  }
  if (static_cast<int>(steps_.size()) == n_)
    emit_front(next_state, false, replay);
  if (truncated)
    steps_.clear();
}

}  // namespace hydestoc
