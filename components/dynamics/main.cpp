// hydestoc-dynamics: the Simbody vehicle as a DDS node.
//   EpisodeStart -> VehicleState(0); ActuatorCommand(k) + WindForce(k)
//   -> VehicleState(k+1), and EpisodeResult when the episode ends.
// A command that is not finite or out of its range, or that belongs to
// another episode or an earlier step, is refused, counted, never applied.

#include <spdlog/spdlog.h>

#include <cmath>
#include <optional>

#include "components/bus/convert.h"
#include "components/bus/lockstep_member.h"
#include "components/bus/node_runtime.h"
#include "components/bus/node_setup.h"
#include "components/bus/roles.h"
#include "components/bus/step_cache.h"
#include "components/dynamics/dynamics.h"

using namespace hydestoc;       // NOLINT: a node's main
using namespace hydestoc::bus;  // NOLINT

int main(int argc, char** argv) {
  return run_node(
      argc, argv, "hydestoc-dynamics", "The vehicle dynamics (Simbody), each lockstep step.",
      nullptr, [&](const NodeConfig& config, NodeRuntime& node) {
        Reader<hydestoc_msg_ActuatorCommand> command_reader(node.participant());
        Reader<hydestoc_msg_WindForce> wind_reader(node.participant());
        Writer<hydestoc_msg_VehicleState> state_writer(node.participant());
        Writer<hydestoc_msg_EpisodeResult> result_writer(node.participant());
        node.waitset().attach(command_reader.condition());
        node.waitset().attach(wind_reader.condition());

        Dynamics dynamics(config.vehicle, config.scenarios.rules);
        std::optional<hydestoc_msg_EpisodeStart> episode;
        StepCache<hydestoc_msg_ActuatorCommand> commands;
        StepCache<hydestoc_msg_WindForce> winds;
        const double psi_max = config.vehicle.nozzle_max_angle_rad;
        auto current = [&](const auto& m) {
          return episode && m.campaign == episode->campaign && m.episode == episode->episode &&
                 m.step >= dynamics.state().step;
        };
        auto publish_state = [&](const hydestoc_msg_EpisodeStart& e) {
          hydestoc_msg_VehicleState s = to_msg(dynamics.state());
          stamp_episode(s, e);
          s.done = dynamics.done();
          state_writer.write(s);
        };
        std::int64_t refused_seen = 0;
        LockstepMember::Handlers h;
        h.drain = [&](bool acting) {
          if (!acting) {  // not on the roster: no episode of its own, and reset clears them
            command_reader.take_all();
            wind_reader.take_all();
            return;
          }
          commands.take_from(command_reader, node.rig(), step_key<hydestoc_msg_ActuatorCommand>,
                             [&](const hydestoc_msg_ActuatorCommand& c) {
                               const bool in_range = std::isfinite(c.fe) && std::isfinite(c.fs) &&
                                                     std::isfinite(c.psi_rad) && c.fe >= 0.0 &&
                                                     c.fe <= 1.0 && std::abs(c.fs) <= 1.0 &&
                                                     std::abs(c.psi_rad) <= psi_max;
                               return current(c) && (in_range || !c.valid);
                             });
          winds.take_from(wind_reader, node.rig(), step_key<hydestoc_msg_WindForce>,
                          [&](const hydestoc_msg_WindForce& w) { return current(w) && usable(w); });
          const std::int64_t refused = commands.refused() + winds.refused();
          if (refused > refused_seen) {
            spdlog::warn("refused {} bad sample(s) on the wire ({} so far)", refused - refused_seen,
                         refused);
            refused_seen = refused;
          }
        };
        h.reset = [&](const hydestoc_msg_EpisodeStart& e) {
          episode = e;
          commands.clear();
          winds.clear();
          dynamics.reset(plan_of(config, e));
          publish_state(e);
        };
        h.step = [&](const hydestoc_msg_Tick& t, const RosterSenders& senders) {
          const hydestoc_msg_ActuatorCommand* c =
              commands.find(step_key(t), senders.of_role(kArbiterRole));
          const hydestoc_msg_WindForce* w = winds.find(step_key(t), senders.of_role(kWindRole));
          if (!c || (t.wind_active && !w))
            return StepStatus::kWaiting;
          if (!c->valid) {
            dynamics.abort_as_rig_fault("no usable guidance command");
          } else {
            WindForce wind;
            if (t.wind_active)
              wind = WindForce{w->fx_n, w->fy_n};
            dynamics.step(ActuatorCommand{c->fe, c->fs, c->psi_rad}, wind);
            publish_state(*episode);
          }
          if (!dynamics.done())
            return StepStatus::kDone;
          hydestoc_msg_EpisodeResult r = to_msg(dynamics.result());
          stamp_episode(r, t);
          r.fallbacks = c->fallbacks;
          result_writer.write(r);
          return StepStatus::kEpisodeOver;
        };
        h.foreign = [&] { return commands.foreign() + winds.foreign(); };
        LockstepMember member(node.participant(), node.waitset(), {kDynamicsRole, ""},
                              config.digest, h);
        return member.run(node.stop());
      });
}
