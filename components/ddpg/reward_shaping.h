#pragma once

// The reward-shaping function (RSF) of the PbGA search: the reference reward
// of vehicle.md with a coefficient on every term and a form on every state
// term (method.md §2). On the normalised state s (sim/normalised_state.h):
//   Phi_w(s) = -200 w_pos sqrt(w_x f(s0) + w_y f(s1))
//              -100 w_vel sqrt(w_vx f(s2) + w_vy f(s3))
//              -1000 w_theta g(s4) - 30 w_omega g(s5)
//              + 20 w_L legL + 20 w_R legR - [s3 > 0]
//   r = [Phi_w(s') - Phi_w(s) - 0.3 w_Fe p - 0.3 w_Fs s_side - 100 w_psi |psi|] / 10
// with f(z) = z^2 or |z| (inside the norms) and g(z) = |z| or z^2 per term;
// on the terminal step r is -10 for a failure and +10 at rest on the pad.
// One chromosome type for the trainer and the GA: 13 coefficients, 6 forms.

#include <array>
#include <filesystem>
#include <string>

#include "sim/base/config_reader.h"
#include "sim/normalised_state.h"

namespace hydestoc {

enum class TermForm { kSquare, kAbs };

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

  /// The shaping potential of a state with its foot contacts.
  double potential(const NormalisedState& s, bool leg_left, bool leg_right) const;
  /// The reward of a non-terminal step from potential `before` to `after`,
  /// with main-engine throttle p, side-thruster power and nozzle angle.
  double step_reward(double before, double after, double throttle, double side_power,
                     double nozzle_rad) const;
};

/// Reads and validates an RSF individual (config/rsf/*.yaml).
RewardShaping load_reward_shaping(const std::filesystem::path& file);
RewardShaping parse_reward_shaping(const ConfigNode& root);

}  // namespace hydestoc
