#pragma once

// DDPG training on the local rig (hydestoc-train). The state
// standardisation is fitted first from random-action episodes; then each
// training episode acts with the actor plus Ornstein-Uhlenbeck noise (each
// action flown for action_repeat control steps), stores every transition
// and, once the replay holds a batch, updates once per action. Every
// `validate_every` episodes the noise-free actor flies a fixed set of
// validation episodes (their own seed), the policy with the best mean
// fitness is kept, and a checkpoint is written. Every random draw comes
// from a stream of the training seed, so the same seed gives the same
// policy, bit for bit, whether or not the run was killed and resumed.

#include <cstdint>
#include <filesystem>
#include <string>

#include "components/ddpg/agent.h"
#include "components/ddpg/ou_noise.h"
#include "components/ddpg/reward_shaping.h"
#include "components/rig/local_rig.h"
#include "tuning/training/landing_env.h"

namespace hydestoc {

struct TrainerSettings {
  DdpgSettings agent;
  enum class Exploration { kOrnsteinUhlenbeck, kShrink };
  Exploration exploration = Exploration::kOrnsteinUhlenbeck;
  OuSettings noise{0.15, 0.2, 1.0, 0.0};
  ShrinkNoiseSettings shrink;  ///< the original's a' = 0.8 a + N(0, 0.4^2), if chosen
  std::uint64_t episodes = 500;
  std::int64_t max_steps = 500;  ///< control steps per training episode (a truncation)
  std::uint64_t seed = 1;
  std::uint64_t replay_capacity = 1000000;
  int standardisation_episodes = 20;
  /// Rewards are stored times this.
  double reward_scale = 1.0;
  /// Transitions span this many steps (components/ddpg/n_step_window.h);
  /// the critic then bootstraps with gamma^n_step.
  int n_step = 1;
  /// Each agent action is flown for this many control steps, their rewards
  /// summed (tuning/training/action_repeat.h); the policy records it and is flown so.
  int action_repeat = 1;
  /// The first action is held this many control steps (0: action_repeat);
  /// 1 decides again on the first state the start's kick has moved
  /// (components/ddpg/action_schedule.h). The policy records it.
  int first_hold = 0;
  /// The agent's fe <= 0 flies as pulses of the engine's minimum throttle
  /// (sim/engine_pulses.h) instead of the engine off; the policy records it.
  bool engine_pulses = false;
  /// The policy's standardised state is clipped to +-state_clip (0: none):
  /// a run-away state then cannot saturate the actor for good.
  double state_clip = 5.0;
  std::uint64_t validate_every = 20;
  int validation_episodes = 20;
  /// Which validation's policy is kept: the best mean fitness (the first
  /// if tied), or with kPrecise, of those tied on it the lowest mean
  /// precision error (miss + |td_vy|): the fitness saturates once its
  /// terms are met (1 m, 2 m/s), and the first to reach it is not the
  /// most precise.
  enum class Keep { kFitness, kPrecise };
  Keep keep = Keep::kFitness;
  bool tvc = true;
};

/// The agent's decisions per training episode: max_steps control steps in
/// the holds of the schedule, the last one perhaps cut short.
std::int64_t agent_steps(const TrainerSettings& settings);
/// The two profiles: "paper" (the original agent's settings, docs/learning.md) and "small"
/// (the default); an unknown name is refused.
TrainerSettings trainer_profile(const std::string& name);
/// Refuses (InputError, naming the option) a learning rate, tau or sigma out
/// of range, an action repeat outside 1..60 (a first hold outside 0..it), a
/// batch below 1, or zero episodes.
void validate_settings(const TrainerSettings& settings);

struct TrainingJob {
  RigSetup setup;
  RewardShaping rsf;
  TrainerSettings settings;
  std::filesystem::path dir;  ///< written as DIR.partial, renamed at the end
  std::string trained_by;     ///< recorded in the policy
  /// config_digest() of the files `setup` was read from (in the fingerprint).
  std::uint64_t config_digest = 0;
  /// Go on from DIR.partial's checkpoint; without it an existing
  /// DIR.partial is refused rather than overwritten.
  bool resume = false;
};

struct TrainingOutcome {
  double best_validation_fitness = -1.0;
  int best_validation_landed = 0;
  double best_validation_error = 0.0;  ///< its mean precision error
  std::uint64_t best_episode = 0;
};

/// Names the training configuration (settings, RSF, scenarios, files): a
/// checkpoint is resumed only by the same one.
std::uint64_t training_fingerprint(const TrainingJob& job);

/// Trains and writes DIR/policy.json (the best), DIR/train.csv,
/// DIR/validation.csv and DIR/learning_curve.png.
TrainingOutcome train(const TrainingJob& job);
/// The same on another environment (the job's setup and RSF then serve only
/// the fingerprint).
TrainingOutcome train(const TrainingJob& job, TrainingEnvironment& env);

}  // namespace hydestoc
