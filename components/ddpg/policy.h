#pragma once

// A trained DDPG policy as the guidance uses it: the actor network, the
// state standardisation fitted before training, the action scaling, and
// where it came from (the reward-shaping individual, the seed, the build).
//
// The file (JSON) is versioned, self-describing and checksummed: FNV-1a 64
// over the canonical text of everything but the checksum. A truncated,
// corrupted or mismatched file is refused naming the file and the fault.
// Floats are written in the shortest form that reads back to the same bits.
//
// The policy's input is the normalised state (sim/normalised_state.h) plus
// the two foot contacts, standardised: z = (s - mean) / std, clipped to
// +-state_clip (version 2; a version-1 file has no clip), so a state far
// outside what training saw cannot drive the actor's units to extremes.
// A policy trained with each action flown for several control steps says so
// (action_repeat, version 3; earlier files act every step) and is flown the
// same way (HeldPolicy). One trained with the main engine's range extended
// below its minimum as pulses (below_minimum, version 4; earlier files
// `off`: fe <= 0 is the engine off) is flown so too, and one trained
// deciding again after its first action's first steps (first_hold, version
// 5; earlier files hold it for action_repeat) likewise (action_schedule.h).

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "components/ddpg/action_schedule.h"
#include "components/ddpg/mlp.h"
#include "sim/signals.h"

namespace hydestoc {

inline constexpr int kPolicyStateSize = 8;   ///< dx, dy, vx, vy, theta, omega, legL, legR
inline constexpr int kPolicyActionSize = 3;  ///< fe, fs, psi

struct Policy {
  static constexpr int kVersion = 5;
  static constexpr int kMaxActionRepeat = 60;  ///< one second at 60 Hz

  Mlp<float> actor;
  std::array<float, kPolicyStateSize> state_mean{};
  std::array<float, kPolicyStateSize> state_std{};
  float state_clip = 0.0f;  ///< |z| at most this; 0: no clip
  /// A new action every this many control steps (version 3; 1 before).
  int action_repeat = 1;
  /// The first action held this many steps, 1..action_repeat; 0:
  /// action_repeat (version 5; 0 before).
  int first_hold = 0;
  /// fe <= 0 flies as pulses of the minimum throttle whose mean is
  /// offset + gain*fe (sim/engine_pulses.h), not as the engine off (version 4).
  bool engine_pulses = false;
  /// tanh outputs times these: fe, fs, psi (rad).
  std::array<float, kPolicyActionSize> action_scale{1.0f, 1.0f, 0.2617994f};
  std::string rsf;         ///< name of the reward-shaping individual
  std::uint64_t seed = 0;  ///< training seed
  std::string trained_by;  ///< the command (without where it wrote)
  /// What else its bits depend on (version 2): the digest of the vehicle
  /// and scenario files trained on, and the build (compiler, type, ISA).
  std::uint64_t config_digest = 0;
  std::string build;

  /// act()'s standardised input, kept so that a step allocates nothing.
  Eigen::MatrixXf act_input;

  /// A state vector; of fixed size, so that making one allocates nothing.
  using Features = Eigen::Matrix<float, kPolicyStateSize, 1>;

  ActionSchedule schedule() const { return ActionSchedule{action_repeat, first_hold}; }
  /// The state vector the actor sees for a measurement (before standardising).
  static Features features(const Measurement& m);
  /// z = (features - state_mean) / state_std within +-state_clip: what the
  /// actor sees.
  Features standardised(const Eigen::Ref<const Eigen::VectorXf>& features) const;
  /// The actor's tanh-range actions for `features` (before action_scale):
  /// the actor's output, valid until the next act(). Allocates nothing after
  /// the first call (the buffers keep their size).
  Eigen::Ref<const Eigen::VectorXf> act(const Eigen::Ref<const Eigen::VectorXf>& features);
  /// The command for one measurement.
  ActuatorCommand command(const Measurement& m);
};

/// "off" (fe <= 0 is the engine off) or "pulses" (Policy::engine_pulses).
std::string_view below_minimum_name(bool engine_pulses);
/// Whether `name` is "pulses"; anything but "off" or "pulses" is refused
/// (InputError, naming `what`).
bool parse_below_minimum(const std::string& name, const std::string& what);
/// Refuses (InputError, naming `what`) an action repeat outside 1..kMaxActionRepeat.
void check_action_repeat(std::int64_t repeat, const std::string& what);
/// Refuses (InputError, naming `what`) a first hold outside 0..repeat.
void check_first_hold(std::int64_t first_hold, int repeat, const std::string& what);

void save_policy(const Policy& policy, const std::filesystem::path& file);
/// Reads versions 1 to 5; refuses (InputError) a missing, truncated,
/// corrupted or mismatched file.
Policy load_policy(const std::filesystem::path& file);
/// The same for a file's text; `file` names it in a refusal.
Policy parse_policy(const std::string& text, const std::filesystem::path& file);

}  // namespace hydestoc
