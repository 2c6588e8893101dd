#pragma once

// The reward-shaping function (RSF) of the PbGA search: the reference reward
// of the original environment (docs/learning.md, "Reward shaping") with a coefficient on every term and a form on every state
// term (method.md §2). On the normalised state s (sim/normalised_state.h):
//   Phi_w(s) = -200 w_pos sqrt(w_x f(s0) + w_y f(s1))
//              -100 w_vel sqrt(w_vx f(s2) + w_vy f(s3))
//              -1000 w_theta g(s4) - 30 w_omega g(s5)
//              + 20 w_L legL + 20 w_R legR - [s3 > 0]
//   r = [Phi_w(s') - Phi_w(s) - 0.3 w_Fe p - 0.3 w_Fs s_side - 100 w_psi |psi|] / 10
// with f(z) = z^2 or |z| (inside the norms) and g(z) = |z| or z^2 per term;
// on the terminal step r is -10 for a failure and, at rest on the pad, +10
// (`landing_bonus: flat`, the original's) or 2 per term of the episode's
// five-term fitness met (`fitness`: a landing at 4 m/s, which the legs survive,
// earns less than one at 1 m/s; the flat bonus cannot tell them apart).
// The potential credits every loss of speed, the legs' too: a touchdown at
// 4 m/s earns what braking from 4 m/s with the engine earns, for no fuel.
// `touchdown_impact: w` takes w times that credit back at the first foot
// contact: -100 w sqrt(vx'^2 + vy'^2) / 10 of the last airborne state (0, the
// original's, by default).
// One chromosome type for the trainer and the GA: 13 coefficients, 6 forms.

#include <array>
#include <filesystem>
#include <string>
#include <string_view>

#include "sim/base/config_reader.h"
#include "sim/normalised_state.h"

namespace hydestoc {

enum class TermForm { kSquare, kAbs };
enum class LandingBonus { kFlat, kFitness };

struct RewardShaping {
  /// pos, x, y, vel, vx, vy, theta, omega, leg_left, leg_right, main_engine,
  /// side_engines, nozzle.
  static constexpr std::array<const char*, 13> kWeightNames{
      "pos",   "x",        "y",         "vel",         "vx",           "vy",    "theta",
      "omega", "leg_left", "leg_right", "main_engine", "side_engines", "nozzle"};
  /// x, y, vx, vy, theta, omega.
  static constexpr std::array<const char*, 6> kFormNames{"x", "y", "vx", "vy", "theta", "omega"};

  std::string name;
  std::array<double, 13> weights{};
  std::array<TermForm, 6> forms{};
  LandingBonus landing_bonus = LandingBonus::kFlat;
  double touchdown_impact = 0.0;

  /// The shaping potential of a state with its foot contacts.
  double potential(const NormalisedState& s, bool leg_left, bool leg_right) const;
  /// The reward of a non-terminal step from potential `before` to `after`,
  /// with main-engine throttle p, side-thruster power and nozzle angle.
  double step_reward(double before, double after, double throttle, double side_power,
                     double nozzle_rad) const;
  /// The reward of the terminal step: -10 for a failure, the landing bonus
  /// for a rest on the pad (its five-term fitness, 0..5, given).
  double terminal_reward(bool landed, double fitness) const;
  /// Added to the reward of the step of the first foot contact, from the
  /// last state before it.
  double touchdown_reward(const NormalisedState& last_airborne) const;
};

std::string_view landing_bonus_name(LandingBonus b);

/// Reads and validates an RSF individual (config/rsf/*.yaml).
RewardShaping load_reward_shaping(const std::filesystem::path& file);
RewardShaping parse_reward_shaping(const ConfigNode& root);

}  // namespace hydestoc
