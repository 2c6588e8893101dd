// hydestoc-bench-relay: a bare member of the DDS rig for the lockstep
// benchmark. It plays one role (dynamics, sensor, wind, pid, arbiter) with
// the same topics, QoS and lockstep member as the real node, but only
// forwards a sample: no logic. The chain it makes has the real set's shape,
// so the real set's rate over this one's is the suite's overhead.
//   hydestoc-bench-relay --role sensor --rig 9 [--episode-steps 680]

#include <cmath>
#include <optional>

#include "components/arbiter/arbiter.h"
#include "components/bus/convert.h"
#include "components/bus/lockstep_member.h"
#include "components/bus/node_runtime.h"
#include "components/bus/node_setup.h"
#include "components/bus/roles.h"
#include "components/bus/step_cache.h"
#include "components/campaign/campaign.h"
#include "sim/base/tool_main.h"

using namespace hydestoc;       // NOLINT: a tool's main
using namespace hydestoc::bus;  // NOLINT

namespace {

template <typename Out, typename In>
Out stamped(const In& in) {
  Out out{};
  stamp_step(out, in);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("A bare lockstep member that only forwards samples (benchmark).",
               "hydestoc-bench-relay");
  std::string role;
  std::uint32_t rig = 0;
  std::int64_t episode_steps = 680;
  app.add_option("--role", role, "dynamics, sensor, wind, pid or arbiter")
      ->required()
      ->check(CLI::IsMember({"dynamics", "sensor", "wind", "pid", "arbiter"}));
  app.add_option("--rig", rig, "rig id")->check(CLI::Range(0, 230));
  app.add_option("--episode-steps", episode_steps, "dynamics: steps per episode")
      ->check(CLI::PositiveNumber);
  return run_tool(app, argc, argv, [&] {
    NodeRuntime node(rig);
    const Participant& p = node.participant();
    // Only the topics the real node of this role reads and writes.
    const bool is_dynamics = role == "dynamics", is_sensor = role == "sensor",
               is_wind = role == "wind", is_pid = role == "pid", is_arbiter = role == "arbiter";
    std::optional<Reader<hydestoc_msg_VehicleState>> states;
    std::optional<Reader<hydestoc_msg_Measurement>> measurements;
    std::optional<Reader<hydestoc_msg_GuidanceCommand>> commands;
    std::optional<Reader<hydestoc_msg_ActuatorCommand>> actuators;
    std::optional<Reader<hydestoc_msg_WindForce>> winds;
    std::optional<Writer<hydestoc_msg_VehicleState>> state_out;
    std::optional<Writer<hydestoc_msg_Measurement>> measurement_out;
    std::optional<Writer<hydestoc_msg_GuidanceCommand>> command_out;
    std::optional<Writer<hydestoc_msg_ActuatorCommand>> actuator_out;
    std::optional<Writer<hydestoc_msg_WindForce>> wind_out;
    std::optional<Writer<hydestoc_msg_EpisodeResult>> result_out;
    if (is_sensor || is_wind)
      states.emplace(p);
    if (is_pid || is_arbiter)
      measurements.emplace(p);
    if (is_arbiter)
      commands.emplace(p);
    if (is_dynamics) {
      actuators.emplace(p);
      winds.emplace(p);
      state_out.emplace(p);
      result_out.emplace(p);
    }
    if (is_sensor)
      measurement_out.emplace(p);
    if (is_wind)
      wind_out.emplace(p);
    if (is_pid)
      command_out.emplace(p);
    if (is_arbiter)
      actuator_out.emplace(p);
    StepCache<hydestoc_msg_VehicleState> state_cache;
    StepCache<hydestoc_msg_Measurement> measurement_cache;
    StepCache<hydestoc_msg_GuidanceCommand> command_cache;
    StepCache<hydestoc_msg_ActuatorCommand> actuator_cache;
    StepCache<hydestoc_msg_WindForce> wind_cache;
    auto all = [](const auto&) { return true; };
    if (states)
      node.waitset().attach(states->condition());
    if (measurements)
      node.waitset().attach(measurements->condition());
    if (commands)
      node.waitset().attach(commands->condition());
    if (actuators)
      node.waitset().attach(actuators->condition());
    if (winds)
      node.waitset().attach(winds->condition());
    std::string name;
    LockstepMember::Handlers h;
    h.drain = [&](bool /*acting: cached either way*/) {
      if (states)
        state_cache.take_from(*states, rig, step_key<hydestoc_msg_VehicleState>, all);
      if (measurements) {
        measurement_cache.take_from(*measurements, rig, step_key<hydestoc_msg_Measurement>, all);
      }
      if (commands) {
        command_cache.take_from(*commands, rig, step_key<hydestoc_msg_GuidanceCommand>, all);
      }
      if (actuators) {
        actuator_cache.take_from(*actuators, rig, step_key<hydestoc_msg_ActuatorCommand>, all);
      }
      if (winds)
        wind_cache.take_from(*winds, rig, step_key<hydestoc_msg_WindForce>, all);
    };
    h.reset = [&](const hydestoc_msg_EpisodeStart& e) {
      if (!is_dynamics)
        return;
      hydestoc_msg_VehicleState s{};
      stamp_episode(s, e);
      state_out->write(s);
    };
    h.step = [&](const hydestoc_msg_Tick& t, const RosterSenders& senders) {
      const StepKey k = step_key(t);
      if (role == "sensor" || role == "wind") {
        const auto* s = state_cache.find(k, senders.of_role(kDynamicsRole));
        if (!s)
          return StepStatus::kWaiting;
        if (s->done)  // as the real node: the state after the last step ends the chain
          return StepStatus::kEpisodeOver;
        if (role == "sensor")
          measurement_out->write(stamped<hydestoc_msg_Measurement>(*s));
        if (role == "wind")
          wind_out->write(stamped<hydestoc_msg_WindForce>(*s));
      } else if (role == "pid") {
        const auto* m = measurement_cache.find(k, senders.of_role(kSensorRole));
        if (!m)
          return StepStatus::kWaiting;
        auto c = stamped<hydestoc_msg_GuidanceCommand>(*m);
        copy_text(c.source, kPidSource);
        copy_text(c.member, name);
        command_out->write(c);
      } else if (role == "arbiter") {
        const auto* m = measurement_cache.find(k, senders.of_role(kSensorRole));
        if (!m || !command_cache.find(k, senders.of_member(t.source_members[0])))
          return StepStatus::kWaiting;
        auto a = stamped<hydestoc_msg_ActuatorCommand>(*m);
        a.valid = true;
        actuator_out->write(a);
      } else {
        if (!actuator_cache.find(k, senders.of_role(kArbiterRole)) ||
            (t.wind_active && !wind_cache.find(k, senders.of_role(kWindRole)))) {
          return StepStatus::kWaiting;
        }
        auto s = stamped<hydestoc_msg_VehicleState>(t);
        s.step = t.step + 1;
        s.done = s.step >= episode_steps;
        state_out->write(s);
        if (!s.done)
          return StepStatus::kDone;
        hydestoc_msg_EpisodeResult r{};
        stamp_episode(r, t);
        r.steps = s.step;
        result_out->write(r);
        return StepStatus::kEpisodeOver;
      }
      return StepStatus::kDone;
    };
    const bool guidance = role == "pid";
    LockstepMember member(p, node.waitset(),
                          {guidance ? "guidance" : role, guidance ? kPidSource : ""},
                          config_digest({}, {}, {}), h);
    name = member.name();
    return member.run(node.stop());
  });
}
