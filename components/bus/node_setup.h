#pragma once

// What every DDS node takes on its command line (--rig, the configuration
// files) and the files loaded from it.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <filesystem>
#include <functional>

#include "components/bus/node_runtime.h"
#include "lander.h"
#include "sim/scenario.h"
#include "sim/vehicle_config.h"

namespace hydestoc::bus {

struct NodeOptions {
  std::uint32_t rig = 0;
  std::filesystem::path vehicle_file;
  std::filesystem::path scenarios_file;
  std::filesystem::path gains_file;
};

/// Adds --rig, --vehicle, --scenarios and --gains: every member takes all
/// three files, so that the clock can check they all fly the same ones.
void add_node_options(CLI::App& app, NodeOptions& options);

struct NodeConfig {
  VehicleConfig vehicle;
  ScenarioFile scenarios;
  /// The gains file (the shipped one where none is given): in the digest
  /// of every member, loaded by the PID's.
  std::filesystem::path gains_file;
  std::uint64_t digest = 0;  ///< config_digest() of the three files
};

/// Loads (and validates) the vehicle and scenarios, the shipped ones where
/// none is given, and digests all three files.
NodeConfig load_node_config(const NodeOptions& options);

/// The plan of the episode `start` names, drawn from the node's files as
/// every member draws it (the same start gives the same plan everywhere).
Scenario plan_of(const NodeConfig& config, const hydestoc_msg_EpisodeStart& start);

/// The frame of every node's main: the command line (--rig, the files, the
/// real-time mode's --rt flags, and what `add_options` adds), the logger,
/// the files loaded, the real-time mode if asked, the runtime (stop signal,
/// participant, waitset), then `body`. Returns the exit status.
int run_node(int argc, char** argv, const char* name, const char* description,
             const std::function<void(CLI::App&)>& add_options,
             const std::function<int(const NodeConfig&, NodeRuntime&)>& body);

}  // namespace hydestoc::bus
