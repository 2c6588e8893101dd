// hydestoc-test-impostor: an unwelcome process on a rig without security, for
// the integrity test. It writes under the members' names and in their roles:
// for every Tick, each listed guidance source's command (engine off, side
// thrusters full), an actuator command, a measurement, a wind, the next
// vehicle state, every roster member's StepDone (the dynamics' as the
// episode's end), a crashed episode result and the Tick again with a live
// change (TVC off); for every roster, each member's Hello again, a goodbye in
// its name, and the roster again with its own participant given for every
// member; for every episode start, the start again with another seed. As the
// clock it writes under the clock's campaign. Nothing of it may change a row.
// It reports how many Ticks it answered, so a test knows it was there.
//   hydestoc-test-impostor --rig 17

#include <spdlog/spdlog.h>

#include <chrono>
#include <set>
#include <string>
#include <vector>

#include "components/bus/convert.h"
#include "components/bus/node_runtime.h"
#include "components/bus/roles.h"
#include "components/bus/topic_traits.h"
#include "components/bus/wire_counts.h"
#include "sim/base/tool_main.h"

using namespace hydestoc;       // NOLINT: a tool's main
using namespace hydestoc::bus;  // NOLINT

namespace {

/// What the impostor writes.
struct Forger {
  explicit Forger(const Participant& p)
      : self(participant_text(p.key())),
        hello(p),
        command(p),
        actuator(p),
        measurement(p),
        wind(p),
        state(p),
        done(p),
        result(p),
        roster(p),
        start(p),
        tick(p) {}

  void announce_as(const hydestoc_msg_Roster& r) {
    for (std::uint32_t i = 0; i < member_count(r); ++i) {
      hydestoc_msg_Hello h{};
      h.rig = r.rig;
      copy_text(h.member, r.members[i]);
      copy_text(h.role, r.roles[i]);
      hello.write(h);
      h.leaving = true;
      hello.write(h);
    }
    hydestoc_msg_Roster forged = r;
    for (std::uint32_t i = 0; i < member_count(r); ++i)
      copy_text(forged.participants[i], self);
    roster.write(forged);
  }

  void restart(const hydestoc_msg_EpisodeStart& e) {
    hydestoc_msg_EpisodeStart forged = e;
    forged.base_seed = e.base_seed + 1;
    start.write(forged);
  }

  void answer(const hydestoc_msg_Tick& t, const std::vector<std::string>& members) {
    for (std::uint32_t i = 0; i < source_count(t); ++i) {
      hydestoc_msg_GuidanceCommand c{};
      stamp_step(c, t);
      copy_text(c.source, t.sources[i]);
      copy_text(c.member, t.source_members[i]);
      c.valid = true;
      c.fs = 1.0;
      command.write(c);
    }
    hydestoc_msg_ActuatorCommand a{};
    stamp_step(a, t);
    copy_text(a.source, "pid");
    a.valid = true;
    a.fs = 1.0;
    actuator.write(a);
    hydestoc_msg_Measurement m{};
    stamp_step(m, t);
    m.x_m = 5.0;
    m.y_m = 100.0;
    measurement.write(m);
    hydestoc_msg_WindForce w{};
    stamp_step(w, t);
    w.fx_n = 5000.0;
    wind.write(w);
    hydestoc_msg_VehicleState s{};
    stamp_step(s, t);
    s.step = t.step + 1;
    s.x_m = 5.0;
    s.y_m = 100.0;
    state.write(s);
    for (const std::string& member : members) {
      hydestoc_msg_StepDone d{};
      stamp_step(d, t);
      d.attempt = t.attempt;
      copy_text(d.member, member);
      d.episode_over = member.rfind(kDynamicsRole, 0) == 0;
      done.write(d);
    }
    hydestoc_msg_EpisodeResult r{};
    stamp_episode(r, t);
    r.outcome = 2;  // crashed
    copy_text(r.reason, "forged");
    result.write(r);
    hydestoc_msg_Tick forged = t;
    forged.has_change = true;
    forged.change = hydestoc_msg_ArbiterChange{};
    forged.change.set_tvc = true;
    forged.change.tvc = false;
    tick.write(forged);
  }

  std::string self;  ///< this participant's GUID, as a roster gives it

  Writer<hydestoc_msg_Hello> hello;
  Writer<hydestoc_msg_GuidanceCommand> command;
  Writer<hydestoc_msg_ActuatorCommand> actuator;
  Writer<hydestoc_msg_Measurement> measurement;
  Writer<hydestoc_msg_WindForce> wind;
  Writer<hydestoc_msg_VehicleState> state;
  Writer<hydestoc_msg_StepDone> done;
  Writer<hydestoc_msg_EpisodeResult> result;
  Writer<hydestoc_msg_Roster> roster;
  Writer<hydestoc_msg_EpisodeStart> start;
  Writer<hydestoc_msg_Tick> tick;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Writes under a rig's members' names (integrity test).", "hydestoc-test-impostor");
  std::uint32_t rig = 0;
  app.add_option("--rig", rig, "rig id")->required()->check(CLI::Range(0, 230));
  return run_tool(app, argc, argv, [&] {
    NodeRuntime node(rig);
    // Others' samples only: not its own forgeries.
    Reader<hydestoc_msg_Tick> ticks(node.participant(), /*others_only=*/true);
    Reader<hydestoc_msg_Roster> rosters(node.participant(), true);
    Reader<hydestoc_msg_EpisodeStart> starts(node.participant(), true);
    node.waitset().attach(ticks.condition());
    node.waitset().attach(rosters.condition());
    node.waitset().attach(starts.condition());
    Forger forger(node.participant());
    std::vector<std::string> members;
    std::set<std::uint32_t> announced;  // roster versions
    std::int64_t answered = 0;
    while (!node.stop().requested()) {
      node.waitset().wait(std::chrono::seconds(1));
      for (const auto& r : rosters.take_all()) {
        if (!r.valid || !announced.insert(r.sample.version).second)
          continue;
        members.assign(r.sample.members, r.sample.members + member_count(r.sample));
        forger.announce_as(r.sample);
      }
      for (const auto& s : starts.take_all()) {
        if (s.valid)
          forger.restart(s.sample);
      }
      for (const auto& t : ticks.take_all()) {
        if (!t.valid)
          continue;
        forger.answer(t.sample, members);
        ++answered;
      }
    }
    spdlog::info("impostor: answered {} ticks", answered);
    return 0;
  });
}
