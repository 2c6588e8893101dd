#pragma once

// n-step transitions for the replay (as in D4PG, Barth-Maron et al. 2018):
// the window holds the episode's steps not yet handed on (fewer than n
// between calls) and hands the replay
// (s_t, a_t, sum_{i<n} gamma^i r_{t+i}, s_{t+n}, done), so a reward reaches
// the critic's target n steps sooner; the agent then bootstraps with gamma^n.
// At a real end every step still in the window goes in with the rewards
// left (nothing to bootstrap); at a truncation they are dropped, since their
// targets would need steps that were never flown. Either way the window is
// empty after an episode's last step. With n = 1 it is the one-step
// transition, bit for bit. The n-step return is not corrected for the
// exploration noise in its later actions (neither is D4PG's). A ring sized
// at construction: adding a step allocates nothing.

#include <Eigen/Dense>
#include <vector>

#include "components/ddpg/replay_buffer.h"

namespace hydestoc {

class NStepWindow {
 public:
  /// n >= 1 (std::invalid_argument otherwise).
  NStepWindow(int state_size, int action_size, int n, double gamma);

  /// One step of the episode; `terminal` is a real end (no bootstrap),
  /// `truncated` an end without one.
  void add(const ReplayBuffer::Column& state, const ReplayBuffer::Column& action, double reward,
           const ReplayBuffer::Column& next_state, bool terminal, bool truncated,
           ReplayBuffer& replay);

 private:
  /// The oldest step's transition to `next_state`, then drops it.
  void emit_oldest(const ReplayBuffer::Column& next_state, bool done, ReplayBuffer& replay);
  int slot(int i) const { return (first_ + i) % n_; }

  int n_;
  double gamma_;
  Eigen::MatrixXf states_, actions_;  ///< a step per column
  std::vector<double> rewards_;
  int first_ = 0;  ///< the oldest step's column
  int held_ = 0;
};

}  // namespace hydestoc
