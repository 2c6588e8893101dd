// hydestoc-SOURCE for each guidance source of the registry
// (components/rig/guidance_source.h) but the PID: hydestoc-ddpg,
// hydestoc-mpc, ... The build names the source (HYDESTOC_SOURCE_KIND).
//   hydestoc-SOURCE [SETTINGS_FLAG FILE] [--source NAME]
//   Measurement(k) -> GuidanceCommand(k) of its source, every step; a step
//   with no usable command is sent as not valid, so the arbiter falls back.

#include <string>

#include "components/bus/guidance_node.h"
#include "components/rig/guidance_source.h"
#include "sim/base/config_dir.h"

using namespace hydestoc;       // NOLINT: a node's main
using namespace hydestoc::bus;  // NOLINT

int main(int argc, char** argv) {
  const SourceKind& kind = guidance_source_kind(HYDESTOC_SOURCE_KIND, "the build");
  const std::string program = "hydestoc-" + kind.name;
  std::string source = kind.name;
  std::filesystem::path file;
  return run_node(
      argc, argv, program.c_str(), kind.node_help.c_str(),
      [&](CLI::App& app) {
        CLI::Option* settings = app.add_option(kind.settings_flag, file, kind.settings_help);
        if (kind.shipped_file.empty())
          settings->required();
        app.add_option("--source", source, "the guidance source name it serves")
            ->capture_default_str();
      },
      [&](const NodeConfig& config, NodeRuntime& node) {
        return run_guidance_node(
            config, node, source,
            kind.load(or_shipped(file, kind.shipped_file.c_str()), config.vehicle)());
      });
}
