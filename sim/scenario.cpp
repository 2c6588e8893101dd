#include "sim/scenario.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "sim/base/input_error.h"
#include "sim/base/rng.h"
#include "sim/planar.h"

namespace hydestoc {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Range range(const ConfigNode& node, std::string_view key, double limit, double scale = 1.0) {
  const std::vector<double> v = node.numbers(key, 2, -limit, limit);
  if (v[0] > v[1]) {
    throw InputError(fmt::format("{}: {}: expected [low, high] with low <= high, got [{}, {}]",
                                 node.origin(), node.path_of(key), v[0], v[1]));
  }
  return {v[0] * scale, v[1] * scale};
}

std::string list_names(const auto& map) {
  std::string out;
  for (const auto& [name, value] : map)
    out += fmt::format("{}{}", out.empty() ? "" : ", ", name);
  return out;
}

WindComponentSpec parse_wind_component(const ConfigNode& node) {
  WindComponentSpec w;
  const std::string model = node.choice("model", {"constant", "epsilon_greedy", "gusts"});
  if (model == "constant") {
    w.model = WindComponentSpec::Model::kConstant;
    w.fx_n = node.number("fx_n", -1e6, 1e6);
    w.fy_n = node.number("fy_n", -1e6, 1e6);
  } else if (model == "epsilon_greedy") {
    w.model = WindComponentSpec::Model::kEpsilonGreedy;
    w.force_n = node.number("force_n", 0.0, 1e6);
    w.epsilon = node.number("epsilon", 0.0, 1.0);
    w.magnitude_scale = range(node, "magnitude_scale", 100.0);
    if (node.has("direction") && node.choice("direction", {"horizontal", "random"}) == "random")
      w.direction = WindComponentSpec::Direction::kRandom;
  } else {
    w.model = WindComponentSpec::Model::kGusts;
    w.probability = node.number("probability", 0.0, 1.0);
    w.horizontal_n = node.number("horizontal_n", 0.0, 1e7);
    w.downward_n = node.number("downward_n", 0.0, 1e7);
  }
  if (w.model != WindComponentSpec::Model::kGusts && node.has("on_ground"))
    w.on_ground = node.boolean("on_ground");
  return w;
}

SensorSpec parse_sensor(const ConfigNode& node, const std::string& name) {
  static constexpr std::array<std::string_view, 6> kKeys{"x_m",    "y_m",       "vx_mps",
                                                         "vy_mps", "theta_deg", "omega_dps"};
  SensorSpec s;
  s.name = name;
  const ConfigNode sigma = node.child("sigma");
  const ConfigNode bias = node.child("bias");
  for (std::size_t i = 0; i < kKeys.size(); ++i) {
    const double scale = i >= 4 ? kDeg : 1.0;
    s.sigma[i] = sigma.number(kKeys[i], 0.0, 1e3) * scale;
    s.bias[i] = bias.number(kKeys[i], -1e3, 1e3) * scale;
  }
  return s;
}

EpisodeRules parse_rules(const ConfigNode& node) {
  EpisodeRules r;
  r.timeout_s = node.number("timeout_s", 0.1, 1e5);
  const ConfigNode rest = node.child("rest");
  r.rest_speed_mps = rest.number("speed_mps", 0.0, 100.0);
  r.rest_omega_radps = rest.number("omega_dps", 0.0, 1e3) * kDeg;
  r.rest_hold_s = rest.number("hold_s", 0.0, 1e3);
  const ConfigNode fitness = node.child("fitness");
  r.fitness.miss_m = fitness.number("miss_m", 0.0, 1e3);
  r.fitness.td_vy_mps = fitness.number("td_vy_mps", 0.0, 1e3);
  r.fitness.td_vx_mps = fitness.number("td_vx_mps", 0.0, 1e3);
  r.fitness.td_tilt_rad = fitness.number("td_tilt_deg", 0.0, 180.0) * kDeg;
  return r;
}

template <typename Map>
const typename Map::mapped_type& lookup(const Map& map, const std::string& name,
                                        const ConfigNode& node, std::string_view key) {
  const auto it = map.find(name);
  if (it == map.end()) {
    throw InputError(fmt::format("{}: {}: expected one of {}, got '{}'", node.origin(),
                                 node.path_of(key), list_names(map), name));
  }
  return it->second;
}

}  // namespace

ScenarioFile parse_scenario_file(const ConfigNode& root) {
  ScenarioFile f;
  f.rules = parse_rules(root.child("episode"));

  const ConfigNode winds = root.child("winds");
  for (const std::string& name : winds.name_keys()) {
    WindSpec spec;
    spec.name = name;
    const ConfigNode wind = winds.child(name);
    for (const std::string& part : wind.keys()) {
      spec.components.push_back(parse_wind_component(wind.child(part)));
    }
    f.winds[name] = spec;
  }
  const ConfigNode sensors = root.child("sensors");
  for (const std::string& name : sensors.name_keys()) {
    f.sensors[name] = parse_sensor(sensors.child(name), name);
  }

  const ConfigNode sets = root.child("sets");
  for (const std::string& name : sets.name_keys()) {
    const ConfigNode node = sets.child(name);
    ScenarioSet s;
    s.name = name;
    const ConfigNode start = node.child("start");
    s.feet_height_m = start.number("feet_height_m", 0.0, 1e4);
    s.x_m = range(start, "x_m", 1e4);
    s.vx_mps = range(start, "vx_mps", 1e3);
    s.vy_mps = range(start, "vy_mps", 1e3);
    s.theta_rad = range(start, "theta_deg", 90.0, kDeg);
    s.omega_radps = range(start, "omega_dps", 1e3, kDeg);
    const ConfigNode kick = node.child("initial_kick");
    s.kick_fx_n = range(kick, "fx_n", 1e7);
    s.kick_fy_n = range(kick, "fy_n", 1e7);
    s.actuator_noise = node.choice("actuator_noise", {"off", "reference"}) == "reference";
    s.wind = lookup(f.winds, node.text("wind"), node, "wind");
    s.sensor = lookup(f.sensors, node.text("sensor"), node, "sensor");
    f.sets[name] = s;
  }
  if (f.sets.empty()) {
    throw InputError(fmt::format("{}: sets: expected at least one scenario set", root.origin()));
  }
  root.check_no_unknown_keys();
  return f;
}

ScenarioFile load_scenario_file(const std::filesystem::path& file) {
  return parse_scenario_file(ConfigNode::load_file(file));
}

const ScenarioSet& ScenarioFile::set(const std::string& name, std::string_view what) const {
  const auto it = sets.find(name);
  if (it == sets.end()) {
    throw InputError(fmt::format("{}: expected one of {}, got '{}'", what, list_names(sets), name));
  }
  return it->second;
}

const WindSpec& ScenarioFile::wind(const std::string& name) const {
  const auto it = winds.find(name);
  if (it == winds.end()) {
    throw InputError(fmt::format("--wind: expected one of {}, got '{}'", list_names(winds), name));
  }
  return it->second;
}

Scenario draw_scenario(const ScenarioSet& set, const VehicleConfig& vehicle,
                       std::uint64_t base_seed, std::uint64_t index) {
  Scenario s;
  s.set_name = set.name;
  s.base_seed = base_seed;
  s.index = index;
  s.seed = episode_seed(base_seed, index);
  s.streams = {stream_seed(s.seed, "dynamics"), stream_seed(s.seed, "sensor"),
               stream_seed(s.seed, "wind")};
  Rng rng(stream_seed(s.seed, "scenario"));
  auto draw = [&rng](const Range& r) { return rng.uniform(r[0], r[1]); };
  s.start.x_m = draw(set.x_m);
  s.start.vx_mps = draw(set.vx_mps);
  s.start.vy_mps = draw(set.vy_mps);
  s.start.theta_rad = draw(set.theta_rad);
  s.start.omega_radps = draw(set.omega_radps);
  s.kick_fx_n = draw(set.kick_fx_n);
  s.kick_fy_n = draw(set.kick_fy_n);
  // Put the lower foot at the set's height, whatever the tilt.
  double lowest = 0.0;
  for (double side : {-1.0, 1.0}) {
    const planar::Vec2 foot =
        planar::rotate(s.start.theta_rad, {side * vehicle.leg_foot_m[0], vehicle.leg_foot_m[1]});
    lowest = std::min(lowest, foot[1]);
  }
  s.start.y_m = set.feet_height_m - lowest;
  s.actuator_noise = set.actuator_noise;
  s.wind = set.wind;
  s.sensor = set.sensor;
  return s;
}

Scenario plan_episode(const ScenarioFile& file, const std::string& set, const std::string& wind,
                      const VehicleConfig& vehicle, std::uint64_t base_seed, std::uint64_t index) {
  Scenario plan = draw_scenario(file.set(set), vehicle, base_seed, index);
  if (!wind.empty())
    plan.wind = file.wind(wind);
  return plan;
}

}  // namespace hydestoc
