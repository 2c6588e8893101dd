#pragma once

// The command-line overrides of a trainer profile's hyper-parameters, one
// set for every tool that trains (hydestoc-train, hydestoc-learncheck):
// unset means the profile's value.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "tuning/training/trainer.h"

namespace hydestoc {

struct TrainerOverrides {
  std::optional<double> actor_lr, critic_lr, tau, gamma, huber, reward_scale, state_clip,
      noise_sigma, noise_theta;
  std::optional<int> batch, n_step, action_repeat, first_hold;
  std::string algorithm = "ddpg";     ///< or td3
  std::string below_minimum = "off";  ///< or pulses
  std::string keep = "fitness";       ///< or precise
};

/// --algorithm, --actor-lr, --critic-lr, --tau, --gamma, --huber,
/// --reward-scale, --state-clip, --batch, --n-step, --action-repeat,
/// --below-minimum, --keep, --noise-sigma, --noise-theta.
void add_trainer_overrides(CLI::App& app, TrainerOverrides& overrides);
/// The given overrides into `settings` (validate_settings checks them).
void apply_trainer_overrides(const TrainerOverrides& overrides, TrainerSettings& settings);

}  // namespace hydestoc
