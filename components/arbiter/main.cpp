// hydestoc-arbiter: the HYDESTOC arbiter as a DDS node.
//   Measurement(k) + GuidanceCommand(k) of every source the Tick lists
//   -> ActuatorCommand(k). A live change carried by Tick(k) applies before
//   step k's selection, exactly where the local rig's --switch-at applies it.

#include <spdlog/spdlog.h>

#include <cmath>
#include <map>
#include <optional>
#include <tuple>

#include "components/arbiter/arbiter.h"
#include "components/bus/convert.h"
#include "components/bus/lockstep_member.h"
#include "components/bus/node_runtime.h"
#include "components/bus/node_setup.h"
#include "components/bus/roles.h"
#include "components/bus/step_cache.h"
#include "components/bus/wire_counts.h"
#include "sim/base/input_error.h"

using namespace hydestoc;       // NOLINT: a node's main
using namespace hydestoc::bus;  // NOLINT

namespace {

/// (campaign, episode, step, member).
using CommandKey = std::tuple<std::uint32_t, std::uint32_t, std::int64_t, std::string>;

CommandKey command_key(const hydestoc_msg_GuidanceCommand& m) {
  return {m.campaign, m.episode, m.step, m.member};
}

}  // namespace

int main(int argc, char** argv) {
  return run_node(
      argc, argv, "hydestoc-arbiter", "The HYDESTOC arbiter: selects each step's actuator command.",
      nullptr, [&](const NodeConfig& config, NodeRuntime& node) {
        Reader<hydestoc_msg_Measurement> measurement_reader(node.participant());
        Reader<hydestoc_msg_GuidanceCommand> command_reader(node.participant());
        Writer<hydestoc_msg_ActuatorCommand> actuator_writer(node.participant());
        node.waitset().attach(measurement_reader.condition());
        node.waitset().attach(command_reader.condition());

        Arbiter arbiter(ArbiterSettings{}, config.vehicle);
        std::int64_t changed_at = -1;
        bool bad_mode = false;  // an episode start this arbiter cannot serve
        StepCache<hydestoc_msg_Measurement> measurements;
        StepCache<hydestoc_msg_GuidanceCommand, CommandKey> commands;
        LockstepMember::Handlers h;
        h.drain = [&](bool /*acting: cached either way*/) {
          measurements.take_from(measurement_reader, node.rig(), step_key<hydestoc_msg_Measurement>,
                                 [](const auto& m) { return usable(m); });
          // Non-finite commands are kept: the arbiter's own rule turns them
          // into a counted fallback, as on the local rig.
          commands.take_from(command_reader, node.rig(), command_key,
                             [](const auto&) { return true; });
        };
        h.reset = [&](const hydestoc_msg_EpisodeStart& e) {
          measurements.start_episode(e.campaign, e.episode);
          commands.start_episode(e.campaign, e.episode);
          ArbiterSettings settings;
          try {
            settings = arbiter_settings_of(e);
            bad_mode = false;
          } catch (const InputError& error) {
            spdlog::error("episode {}: {}", e.episode, error.what());
            bad_mode = true;
          }
          arbiter = Arbiter(settings, config.vehicle);
          changed_at = -1;
        };
        h.step = [&](const hydestoc_msg_Tick& t, const RosterSenders& senders) {
          if (t.has_change && changed_at != t.step) {
            try {
              arbiter.apply(from_msg(t.change));
            } catch (const InputError& error) {  // the clock checks changes: never seen
              spdlog::error("step {}: change not applied: {}", t.step, error.what());
            }
            changed_at = t.step;
          }
          const hydestoc_msg_Measurement* m =
              measurements.find(step_key(t), senders.of_role(kSensorRole));
          if (!m)
            return StepStatus::kWaiting;
          GuidanceCommands in;
          for (std::uint32_t i = 0; i < source_count(t); ++i) {
            // The command of the member the Tick names, from the process
            // that announced that member: a source's name is bound to it.
            const hydestoc_msg_GuidanceCommand* c =
                commands.find({t.campaign, t.episode, t.step, t.source_members[i]},
                              senders.of_member(t.source_members[i]));
            if (!c)
              return StepStatus::kWaiting;
            if (c->valid)
              in[t.sources[i]] = command_of(*c);
          }
          const Selection s = bad_mode ? Selection{} : arbiter.select(from_msg(*m), in);
          hydestoc_msg_ActuatorCommand out{};
          stamp_step(out, t);
          copy_text(out.source, s.source);
          put_command(out, s.command);
          if (s.command)
            out.fs_commanded = s.fs_commanded;
          out.fallbacks = arbiter.fallbacks();
          if (s.fell_back)
            spdlog::warn("step {}: fell back to {}", t.step, s.source);
          actuator_writer.write(out);
          return StepStatus::kDone;
        };
        h.foreign = [&] { return measurements.foreign() + commands.foreign(); };
        LockstepMember member(node.participant(), node.waitset(), {kArbiterRole, ""}, config.digest,
                              h);
        return member.run(node.stop());
      });
}
