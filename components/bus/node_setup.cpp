#include "components/bus/node_setup.h"

#include <fmt/format.h>

#include "components/bus/real_time.h"
#include "sim/base/config_dir.h"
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

NodeConfig load_node_config(const NodeOptions& o) {
  NodeConfig c;
  c.vehicle = load_vehicle_config(or_shipped(o.vehicle_file, "vehicle.yaml"));
  c.scenarios = load_scenario_file(or_shipped(o.scenarios_file, "scenarios.yaml"));
  c.gains_file = or_shipped(o.gains_file, "pid_gains.yaml");
  c.digest = config_digest(o.vehicle_file, o.scenarios_file, o.gains_file);
  return c;
}

Scenario plan_of(const NodeConfig& config, const hydestoc_msg_EpisodeStart& start) {
  return plan_episode(config.scenarios, start.scenario, start.wind, config.vehicle, start.base_seed,
                      start.episode);
}

int run_node(int argc, char** argv, const char* name, const char* description,
             const std::function<void(CLI::App&)>& add_options,
             const std::function<int(const NodeConfig&, NodeRuntime&)>& body) {
  CLI::App app(description, name);
  NodeOptions options;
  add_node_options(app, options);
  RealTimeOptions real_time;
  add_real_time_options(app, real_time, kMemberPriority);
  if (add_options)
    add_options(app);
  return run_tool(app, argc, argv, [&] {
    const NodeConfig config = load_node_config(options);
    enter_real_time(real_time);  // before the participant, whose threads it sets
    NodeRuntime node(options.rig);
    return body(config, node);
  });
}

}  // namespace hydestoc::bus
