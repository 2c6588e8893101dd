// hydestoc-arbiter: the HYDESTOC arbiter as a DDS node.
//   Measurement(k) + GuidanceCommand(k) of every source the Tick lists
//   -> ActuatorCommand(k). A live change carried by Tick(k) applies before
//   step k's selection, exactly where the local rig's --switch-at applies it.
//   Under the overrun policy hold (lockstep_clock.h), a source whose command
//   has not come by the Tick's hold_at_us is flown without, as a source that
//   sent nothing, and named in the ActuatorCommand's held list.

#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <tuple>
#include <vector>

#include "components/arbiter/arbiter.h"
#include "components/bus/convert.h"
#include "components/bus/host_clock.h"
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

/// Logs where a source starts to be held, and where it is back on time:
/// not every held step (that would be logging on the step's path).
void log_holds(std::int64_t step, const std::vector<std::string>& held,
               std::set<std::string>& late) {
  std::set<std::string> now(held.begin(), held.end());
  for (const std::string& source : now) {
    if (!late.count(source))
      spdlog::warn("step {}: {} is late: held (flown without it) until it is on time", step,
                   source);
  }
  for (const std::string& source : late) {
    if (!now.count(source))
      spdlog::info("step {}: {} is on time again", step, source);
  }
  late = std::move(now);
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
        // The hold time of the step waiting for late commands (0: none).
        std::int64_t hold_at_us = 0;
        std::set<std::string> late;  // the sources held at the last step, for the log
        bool falling_back = false;   // at the last step, for the log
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
          falling_back = false;
          hold_at_us = 0;
        };
        h.step = [&](const hydestoc_msg_Tick& t, const RosterSenders& senders) {
          hold_at_us = 0;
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
          std::vector<std::string> held;
          const bool holding =
              t.hold_at_us != 0 && monotonic_us(std::chrono::steady_clock::now()) >= t.hold_at_us;
          for (std::uint32_t i = 0; i < source_count(t); ++i) {
            // The command of the member the Tick names, from the process
            // that announced that member: a source's name is bound to it.
            const hydestoc_msg_GuidanceCommand* c =
                commands.find({t.campaign, t.episode, t.step, t.source_members[i]},
                              senders.of_member(t.source_members[i]));
            if (!c && holding) {
              held.emplace_back(t.sources[i]);
              continue;
            }
            if (!c) {
              hold_at_us = t.hold_at_us;
              return StepStatus::kWaiting;
            }
            if (c->valid)
              in[t.sources[i]] = command_of(*c);
          }
          log_holds(t.step, held, late);
          const Selection s = bad_mode       ? Selection{}
                              : held.empty() ? arbiter.select(from_msg(*m), in)
                                             : arbiter.select_or_hold(from_msg(*m), in);
          hydestoc_msg_ActuatorCommand out{};
          stamp_step(out, t);
          copy_text(out.source, s.source);
          put_command(out, s.command);
          if (s.command)
            out.fs_commanded = s.fs_commanded;
          out.fallbacks = arbiter.fallbacks();
          out.held_count = static_cast<std::uint32_t>(held.size());
          for (std::size_t i = 0; i < held.size(); ++i)
            copy_text(out.held[i], held[i]);
          // Where a fallback starts and ends, not at every step of it.
          if (s.fell_back && !falling_back)
            spdlog::warn("step {}: fell back to {}", t.step, s.source);
          else if (!s.fell_back && falling_back)
            spdlog::info("step {}: {} flies again, no fallback", t.step, s.source);
          falling_back = s.fell_back;
          actuator_writer.write(out);
          return StepStatus::kDone;
        };
        h.foreign = [&] { return measurements.foreign() + commands.foreign(); };
        h.wake_at = [&]() -> std::optional<std::chrono::steady_clock::time_point> {
          if (hold_at_us == 0)
            return std::nullopt;
          return from_monotonic_us(hold_at_us);
        };
        LockstepMember member(node.participant(), node.waitset(), {kArbiterRole, ""}, config.digest,
                              h);
        return member.run(node.stop());
      });
}
