#include "components/bus/node_setup.h"

#include <fmt/format.h>

#include "components/rig/campaign.h"
#include "sim/base/input_error.h"
#include "sim/base/tool_main.h"

namespace hydestoc::bus {

void add_node_options(CLI::App& app, NodeOptions& o, bool with_gains) {
  app.add_option("--rig", o.rig, "rig id (its own DDS domain), 0..230")
      ->check(CLI::Range(0, 230))
      ->capture_default_str();
  app.add_option("--vehicle", o.vehicle_file, "vehicle file (default: the shipped one)");
  app.add_option("--scenarios", o.scenarios_file, "scenarios file (default: the shipped one)");
  if (with_gains)
    app.add_option("--gains", o.gains_file, "PID gains (default: the shipped ones)");
}

NodeConfig load_node_config(const NodeOptions& o) {
  const std::filesystem::path dir = shipped_config_dir();
  NodeConfig c;
  c.vehicle = load_vehicle_config(o.vehicle_file.empty() ? dir / "vehicle.yaml" : o.vehicle_file);
  c.scenarios =
      load_scenario_file(o.scenarios_file.empty() ? dir / "scenarios.yaml" : o.scenarios_file);
  c.gains = load_pid_gains(o.gains_file.empty() ? dir / "pid_gains.yaml" : o.gains_file);
  return c;
}

int run_node(int argc, char** argv, const char* name, const char* description, bool with_gains,
             const std::function<void(CLI::App&)>& add_options,
             const std::function<int(const NodeConfig&, NodeRuntime&)>& body) {
  CLI::App app(description, name);
  NodeOptions options;
  add_node_options(app, options, with_gains);
  if (add_options)
    add_options(app);
  return run_tool(app, argc, argv, [&] {
    const NodeConfig config = load_node_config(options);
    NodeRuntime node(options.rig);
    return body(config, node);
  });
}

}  // namespace hydestoc::bus
