// hydestoc-ddpg: a trained DDPG policy as a DDS guidance node.
//   hydestoc-ddpg --policy FILE [--source ddpg]
//   Measurement(k) -> GuidanceCommand(k) of its source, every step.

#include "components/arbiter/arbiter.h"
#include "components/bus/guidance_node.h"
#include "components/rig/guidance_source.h"

using namespace hydestoc;       // NOLINT: a node's main
using namespace hydestoc::bus;  // NOLINT

int main(int argc, char** argv) {
  std::string source = kDdpgSource;
  std::filesystem::path policy_file;
  return run_node(
      argc, argv, "hydestoc-ddpg", "DDPG guidance from a trained policy, each lockstep step.",
      [&](CLI::App& app) {
        app.add_option("--policy", policy_file, "the policy file")->required();
        app.add_option("--source", source, "the guidance source name it serves")
            ->capture_default_str();
      },
      [&](const NodeConfig& config, NodeRuntime& node) {
        return run_guidance_node(config, node, source, policy_source(load_policy(policy_file)));
      });
}
