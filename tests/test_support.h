#pragma once

// Shared helpers of the tests: the shipped configuration, and drops of the
// vehicle with every engine off.

#include <unistd.h>

#include <filesystem>
#include <string>

#include "components/campaign/campaign.h"
#include "components/dynamics/dynamics.h"
#include "sim/scenario.h"
#include "sim/vehicle_config.h"

namespace hydestoc::testing {

inline VehicleConfig shipped_vehicle() {
  return load_vehicle_config(shipped_config_dir() / "vehicle.yaml");
}
inline ScenarioFile shipped_scenarios() {
  return load_scenario_file(shipped_config_dir() / "scenarios.yaml");
}

/// The calm start with its pose replaced.
inline Scenario calm_start(const RigidPose& pose) {
  const ScenarioFile file = shipped_scenarios();
  Scenario s = draw_scenario(file.set("calm"), shipped_vehicle(), 1, 0);
  s.start = pose;
  return s;
}

/// Runs `scenario` with every command zero until the episode ends.
inline EpisodeResult drop(const Scenario& scenario, const VehicleConfig& vehicle) {
  Dynamics dynamics(vehicle, shipped_scenarios().rules);
  dynamics.reset(scenario);
  while (!dynamics.done())
    dynamics.step(ActuatorCommand{}, WindForce{});
  return dynamics.result();
}

/// A fresh, empty temporary folder for one test.
inline std::filesystem::path temp_dir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("hydestoc-test-" + name + "-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace hydestoc::testing
