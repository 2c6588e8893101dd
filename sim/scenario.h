#pragma once

// Scenario sets (config/scenarios.yaml): named, seeded families of episodes.
// A set fixes the start dispersion, the disturbances (initial kick, wind),
// the actuator-noise profile and the sensor noise; draw_scenario() turns
// (set, base seed, episode index) into one episode's concrete start, and
// nothing else goes into it.

#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "sim/base/config_reader.h"
#include "sim/episode_rules.h"
#include "sim/vehicle_config.h"
#include "sim/vehicle_model.h"

namespace hydestoc {

using Range = std::array<double, 2>;  ///< [low, high] of a uniform draw

/// One component of a wind: the models of the wind component.
struct WindComponentSpec {
  enum class Model { kConstant, kEpsilonGreedy, kGusts };
  Model model = Model::kConstant;
  // constant
  double fx_n = 0.0, fy_n = 0.0;
  // epsilon-greedy: a force of force_n * U(scale), its direction and
  // magnitude re-drawn with probability epsilon each step; the direction is
  // +-x (horizontal) or an angle uniform over [0, 2 pi) in the x-y plane
  // (random: the study's, with vertical components)
  enum class Direction { kHorizontal, kRandom };
  double force_n = 0.0, epsilon = 0.0;
  Range magnitude_scale{1.0, 1.0};
  Direction direction = Direction::kHorizontal;
  // constant and epsilon-greedy: blow only while airborne (the original's
  // disturbances, the default), or on the ground too (a stress test of the
  // legs: the vehicle stands in the wind with its engines off)
  bool on_ground = false;
  // gusts (the original's): while airborne, with probability p each step a
  // one-step horizontal force U(-h, h), and independently a downward U(0, d)
  double probability = 0.0, horizontal_n = 0.0, downward_n = 0.0;
};

/// A named wind: the sum of its components (empty: calm air).
struct WindSpec {
  std::string name;
  std::vector<WindComponentSpec> components;
};

/// Gaussian sensor noise and a constant bias per measured quantity, in the
/// order x, y, vx, vy, theta, omega (SI: m, m/s, rad, rad/s).
struct SensorSpec {
  std::string name;
  std::array<double, 6> sigma{};
  std::array<double, 6> bias{};
};

struct ScenarioSet {
  std::string name;
  double feet_height_m = 0.0;  ///< of the lower foot at the start
  Range x_m{}, vx_mps{}, vy_mps{}, theta_rad{}, omega_radps{};
  Range kick_fx_n{}, kick_fy_n{};  ///< a one-step force in the first step
  bool actuator_noise = false;
  WindSpec wind;
  SensorSpec sensor;
};

struct ScenarioFile {
  EpisodeRules rules;
  std::map<std::string, WindSpec> winds;
  std::map<std::string, SensorSpec> sensors;
  std::map<std::string, ScenarioSet> sets;

  /// The set called `name`; an unknown name is refused, listing the known.
  /// Refuses an unknown name, naming the argument `what` it came from.
  const ScenarioSet& set(const std::string& name, std::string_view what = "--scenario") const;
  /// The wind called `name`; an unknown name is refused, listing the known.
  const WindSpec& wind(const std::string& name) const;
};

ScenarioFile load_scenario_file(const std::filesystem::path& file);
ScenarioFile parse_scenario_file(const ConfigNode& root);

/// One episode's concrete start.
struct Scenario {
  std::string set_name;
  std::uint64_t base_seed = 0;
  std::uint64_t index = 0;
  std::uint64_t seed = 0;  ///< episode_seed(base_seed, index)
  RigidPose start;
  double kick_fx_n = 0.0, kick_fy_n = 0.0;
  bool actuator_noise = false;
  WindSpec wind;
  SensorSpec sensor;
  /// Each component's own random stream of the episode (stream_seed of
  /// `seed` by the component's name), so that no draw of one moves another's.
  struct Streams {
    std::uint64_t dynamics = 0, sensor = 0, wind = 0;
  } streams;
};

/// Draws episode `index` of `set` under `base_seed`. The start is upright
/// in position: the lower foot at feet_height_m whatever the tilt.
Scenario draw_scenario(const ScenarioSet& set, const VehicleConfig& vehicle,
                       std::uint64_t base_seed, std::uint64_t index);

/// The one plan of episode `index` of `base_seed` on set `set` of `file`
/// under the wind named `wind` (the set's own where empty): the start, the
/// wind, the sensor and the random stream of each component that the local
/// rig and each DDS member (dynamics, sensor, wind) take. Refuses (InputError) an unknown set or
/// wind.
Scenario plan_episode(const ScenarioFile& file, const std::string& set, const std::string& wind,
                      const VehicleConfig& vehicle, std::uint64_t base_seed, std::uint64_t index);

}  // namespace hydestoc
