#pragma once

// The landing as a reinforcement-learning environment: the local rig a step
// at a time (LocalRig::begin_episode/step), the agent's command its source
// "ddpg" through the arbiter (clamped, the nozzle held at zero with TVC off,
// the side thrusters modulated as the setup's arbiter says). The agent sees the measurement
// (Policy::features); the reward is the reward-shaping function on the true state, with its
// terminal reward for a failed ending or a rest on the pad; a timeout truncates (not terminal).

#include <Eigen/Dense>
#include <cstdint>
#include <optional>
#include <string_view>

#include "components/ddpg/reward_shaping.h"
#include "components/rig/local_rig.h"
#include "sim/engine_pulses.h"

namespace hydestoc {

struct EnvStep {
  Eigen::VectorXf features;  ///< of the next measurement
  double reward = 0.0;
  bool terminal = false;  ///< a real end (not a timeout)
  bool done = false;
};

/// What the trainer trains on: kPolicyStateSize features in,
/// kPolicyActionSize tanh-range actions out.
class TrainingEnvironment {
 public:
  virtual ~TrainingEnvironment() = default;
  /// Episode `index` of the seed `base_seed`; returns the first features.
  virtual Eigen::VectorXf reset(std::uint64_t base_seed, std::uint64_t index) = 0;
  virtual EnvStep step(const Eigen::VectorXf& action) = 0;
  /// Of the episode that just ended (done).
  struct Score {
    double fitness = 0.0;  ///< what validation maximises
    bool success = false;
    std::string_view outcome;
    /// Lower is more precise: the episode's miss plus its |td_vy| (m, m/s;
    /// what `--keep precise` breaks a tie of fitness on).
    double precision_error = 0.0;
  };
  virtual Score score() const = 0;
};

/// Move-only (it owns the Simbody model through Dynamics). Its score is the
/// episode's five-term fitness, success a landing on the pad.
class LandingEnv final : public TrainingEnvironment {
 public:
  /// `engine_pulses`: the agent's fe <= 0 flies as pulses of the minimum
  /// throttle (sim/engine_pulses.h), as HeldPolicy flies such a policy.
  LandingEnv(const RigSetup& setup, const RewardShaping& rsf, bool tvc, bool engine_pulses = false);
  Eigen::VectorXf reset(std::uint64_t base_seed, std::uint64_t index) override;
  /// One control step with tanh-range actions (fe, fs, psi / psi_max).
  EnvStep step(const Eigen::VectorXf& action) override;
  Score score() const override;

 private:
  double potential() const;

  RewardShaping rsf_;
  LocalRig rig_;
  std::optional<EnginePulseTrain> engine_;  ///< with engine_pulses
  bool touched_down_ = false;
};

}  // namespace hydestoc
