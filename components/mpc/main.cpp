// hydestoc-mpc: the receding-horizon MPC guidance as a DDS guidance node.
//   hydestoc-mpc [--mpc FILE] [--source mpc]
//   Measurement(k) -> GuidanceCommand(k) of its source, every step; a step
//   with no usable plan is sent as not valid, so the arbiter falls back.

#include "components/arbiter/guidance_rule.h"
#include "components/bus/guidance_node.h"
#include "components/rig/campaign.h"
#include "components/rig/guidance_source.h"

using namespace hydestoc;       // NOLINT: a node's main
using namespace hydestoc::bus;  // NOLINT

int main(int argc, char** argv) {
  std::string source = kMpcSource;
  std::filesystem::path mpc_file;
  return run_node(
      argc, argv, "hydestoc-mpc", "MPC guidance (Ceres, receding horizon), each lockstep step.",
      [&](CLI::App& app) {
        app.add_option("--mpc", mpc_file, "MPC settings file (default: the shipped mpc.yaml)");
        app.add_option("--source", source, "the guidance source name it serves")
            ->capture_default_str();
      },
      [&](const NodeConfig& config, NodeRuntime& node) {
        return run_guidance_node(
            config, node, source,
            mpc_source(load_mpc_config(or_shipped(mpc_file, "mpc.yaml")), config.vehicle));
      });
}
