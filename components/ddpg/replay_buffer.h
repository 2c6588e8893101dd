#pragma once

// A fixed-capacity ring of transitions (s, a, r, s', done) in column-major
// matrices, overwriting the oldest once full; sample() draws a batch
// uniformly with replacement into caller-owned, pre-sized matrices, so a
// training step allocates nothing.

#include <Eigen/Dense>
#include <cstdint>

#include "sim/base/rng.h"

namespace hydestoc {

/// Copyable.
class ReplayBuffer {
 public:
  using Matrix = Eigen::MatrixXf;

  ReplayBuffer(int state_size, int action_size, std::int64_t capacity);

  /// Takes any float column (a vector, a matrix's column) without a copy.
  using Column = Eigen::Ref<const Eigen::VectorXf>;
  void add(const Column& state, const Column& action, float reward, const Column& next_state,
           bool done);
  std::int64_t size() const { return size_; }
  std::int64_t capacity() const { return capacity_; }
  int state_size() const { return static_cast<int>(states_.rows()); }
  int action_size() const { return static_cast<int>(actions_.rows()); }

  struct Batch {
    Matrix states, actions, rewards, next_states, dones;  ///< samples as columns
    explicit Batch(int state_size = 0, int action_size = 0, int batch = 0);
  };
  /// Fills `batch` (its column count is the batch size).
  void sample(Rng& rng, Batch& batch) const;
  struct Transition {
    Eigen::VectorXf state, action;
    float reward = 0.0f;
    Eigen::VectorXf next_state;
    bool done = false;
  };
  /// Transition `i` (0 = oldest kept); adding them again in order rebuilds
  /// a buffer that samples alike.
  Transition transition(std::int64_t i) const;

 private:
  std::int64_t slot(std::int64_t i) const { return (next_ - size_ + i + capacity_) % capacity_; }

  std::int64_t capacity_;
  std::int64_t size_ = 0;
  std::int64_t next_ = 0;
  Matrix states_, actions_, rewards_, next_states_, dones_;
};

}  // namespace hydestoc
