#include "components/bus/node_setup.h"

#include <fmt/format.h>

#include <fstream>

#include "components/rig/campaign.h"
#include "sim/base/input_error.h"
#include "sim/base/tool_main.h"

namespace hydestoc::bus {

void add_node_options(CLI::App& app, NodeOptions& o) {
  app.add_option("--rig", o.rig, "rig id (its own DDS domain), 0..230")
      ->check(CLI::Range(0, 230))
      ->capture_default_str();
  app.add_option("--vehicle", o.vehicle_file, "vehicle file (default: the shipped one)");
  app.add_option("--scenarios", o.scenarios_file, "scenarios file (default: the shipped one)");
  app.add_option("--gains", o.gains_file, "PID gains file (default: the shipped one)");
}

namespace {

std::filesystem::path or_shipped(const std::filesystem::path& file, const char* name) {
  return file.empty() ? shipped_config_dir() / name : file;
}

}  // namespace

std::uint64_t config_digest(const std::filesystem::path& vehicle,
                            const std::filesystem::path& scenarios,
                            const std::filesystem::path& gains) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const std::filesystem::path& file :
       {or_shipped(vehicle, "vehicle.yaml"), or_shipped(scenarios, "scenarios.yaml"),
        or_shipped(gains, "pid_gains.yaml")}) {
    std::ifstream in(file, std::ios::binary);
    if (!in)
      throw InputError(fmt::format("{}: cannot open the file", file.string()));
    for (char c; in.get(c);) {
      hash ^= static_cast<unsigned char>(c);
      hash *= 0x100000001b3ULL;
    }
  }
  return hash;
}

NodeConfig load_node_config(const NodeOptions& o) {
  NodeConfig c;
  c.vehicle = load_vehicle_config(or_shipped(o.vehicle_file, "vehicle.yaml"));
  c.scenarios = load_scenario_file(or_shipped(o.scenarios_file, "scenarios.yaml"));
  c.gains = load_pid_gains(or_shipped(o.gains_file, "pid_gains.yaml"));
  c.digest = config_digest(o.vehicle_file, o.scenarios_file, o.gains_file);
  return c;
}

int run_node(int argc, char** argv, const char* name, const char* description,
             const std::function<void(CLI::App&)>& add_options,
             const std::function<int(const NodeConfig&, NodeRuntime&)>& body) {
  CLI::App app(description, name);
  NodeOptions options;
  add_node_options(app, options);
  if (add_options)
    add_options(app);
  return run_tool(app, argc, argv, [&] {
    const NodeConfig config = load_node_config(options);
    NodeRuntime node(options.rig);
    return body(config, node);
  });
}

}  // namespace hydestoc::bus
