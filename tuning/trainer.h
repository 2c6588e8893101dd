#pragma once

// DDPG training on the local rig (hydestoc-train). The state
// standardisation is fitted first from random-action episodes; then each
// training episode acts with the actor plus Ornstein-Uhlenbeck noise, stores
// every transition and, once the replay holds a batch, updates once per
// step. Every `validate_every` episodes the noise-free actor flies a fixed
// set of validation episodes (their own seed), and the policy with the best
// mean fitness is kept. Every random draw comes from a stream of the
// training seed, so the same seed gives the same policy, bit for bit.

#include <cstdint>
#include <filesystem>
#include <string>

#include "components/ddpg/agent.h"
#include "components/ddpg/ou_noise.h"
#include "components/ddpg/reward_shaping.h"
#include "components/rig/local_rig.h"

namespace hydestoc {

struct TrainerSettings {
  DdpgSettings agent;
  OuSettings noise{0.15, 0.2, 1.0, 0.0};
  std::uint64_t episodes = 500;
  std::int64_t max_steps = 500;  ///< per training episode (a truncation)
  std::uint64_t seed = 1;
  std::uint64_t replay_capacity = 1000000;
  int standardisation_episodes = 20;
  std::uint64_t validate_every = 25;
  int validation_episodes = 10;
  bool tvc = true;
};

/// The two profiles: "paper" (vehicle.md's original settings) and "small"
/// (the default); an unknown name is refused.
TrainerSettings trainer_profile(const std::string& name);

struct TrainingOutcome {
  double best_validation_fitness = -1.0;
  std::uint64_t best_episode = 0;
};

/// Trains and writes DIR/policy.json (the best), DIR/train.csv and
/// DIR/validation.csv; `trained_by` is recorded in the policy.
TrainingOutcome train(const RigSetup& setup, const RewardShaping& rsf,
                      const TrainerSettings& settings, const std::filesystem::path& dir,
                      const std::string& trained_by);

}  // namespace hydestoc
