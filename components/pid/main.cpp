// hydestoc-pid: the reference PID as a DDS guidance node.
//   Measurement(k) -> GuidanceCommand(k) of source "pid" (every step, selected
//   or not, so that a hand-over is bumpless).

#include "components/bus/guidance_node.h"
#include "components/guidance/guidance_rule.h"
#include "components/pid/pid_source.h"

using namespace hydestoc;       // NOLINT: a node's main
using namespace hydestoc::bus;  // NOLINT

int main(int argc, char** argv) {
  std::string source = kPidSource;
  return run_node(
      argc, argv, "hydestoc-pid", "The reference three-loop PID guidance, each lockstep step.",
      [&](CLI::App& app) {
        app.add_option("--source", source, "the guidance source name it serves")
            ->capture_default_str();
      },
      [&](const NodeConfig& config, NodeRuntime& node) {
        return run_guidance_node(config, node, source,
                                 pid_source(load_pid_gains(config.gains_file), config.vehicle));
      });
}
