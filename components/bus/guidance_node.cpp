#include "components/bus/guidance_node.h"

#include <cmath>

#include "components/bus/convert.h"
#include "components/bus/lockstep_member.h"
#include "components/bus/one_input.h"
#include "components/bus/roles.h"
#include "sim/base/config_dir.h"

namespace hydestoc::bus {

int run_guidance_node(const NodeConfig& config, NodeRuntime& node, const std::string& source,
                      GuidanceSource law) {
  OneInput<hydestoc_msg_Measurement> measurements(node, kSensorRole);
  Writer<hydestoc_msg_GuidanceCommand> command_writer(node.participant());
  std::string member_name;
  LockstepMember::Handlers h =
      measurements.handlers([&](const hydestoc_msg_EpisodeStart&) { law.reset(); },
                            [&](const hydestoc_msg_Tick& t, const hydestoc_msg_Measurement& m) {
                              const std::optional<ActuatorCommand> c = law.command(from_msg(m));
                              hydestoc_msg_GuidanceCommand out{};
                              stamp_step(out, t);
                              copy_text(out.source, source);
                              copy_text(out.member, member_name);
                              put_command(out, c);
                              command_writer.write(out);
                              return StepStatus::kDone;
                            });
  LockstepMember member(node.participant(), node.waitset(), {kGuidanceRole, source}, config.digest,
                        h);
  member_name = member.name();
  return member.run(node.stop());
}

int run_source_node(int argc, char** argv, const SourceKind& kind) {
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

}  // namespace hydestoc::bus
