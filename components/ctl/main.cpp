// hydestoc-ctl: the operator's tool. Sends a live change to a running rig's
// clock and reports whether it took effect, or watches the roster.
//   hydestoc-ctl --rig 3 --change rule=pid+tvc=off                 (next step, from then on)
//   hydestoc-ctl --rig 3 --change h_switch_m=5 --at-step 120         (step 120 of every episode)
//   hydestoc-ctl --rig 3 --change tvc=off --from-episode 10
//   hydestoc-ctl --rig 3 --roster [--wait-member NAME] [--wait-gone NAME]
// Exit status: 0 taken / found, 1 refused by the clock, 3 no answer in time.

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>

#include "components/arbiter/arbiter.h"
#include "components/bus/convert.h"
#include "components/bus/node_runtime.h"
#include "components/bus/topic_traits.h"
#include "components/bus/wire_counts.h"
#include "sim/base/input_error.h"
#include "sim/base/rng.h"
#include "sim/base/tool_main.h"

using namespace hydestoc;       // NOLINT: a tool's main
using namespace hydestoc::bus;  // NOLINT

namespace {

using Clock = std::chrono::steady_clock;

int send_change(NodeRuntime& node, const ArbiterChange& change, std::int64_t at_step,
                std::int64_t from_episode, double timeout_s) {
  Writer<hydestoc_msg_Control> writer(node.participant());
  Reader<hydestoc_msg_ControlAck> acks(node.participant());
  node.waitset().attach(acks.condition());
  hydestoc_msg_Control req{};
  req.rig = node.rig();
  req.request = mix_seed(static_cast<std::uint64_t>(::getpid()),
                         static_cast<std::uint64_t>(Clock::now().time_since_epoch().count()));
  req.change = to_msg(change);
  req.at_step = at_step;
  req.from_episode = from_episode;
  req.every_episode = at_step >= 0;
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(timeout_s));
  // The clock may not have matched this new writer yet: resend until answered.
  while (Clock::now() < deadline && !node.stop().requested()) {
    writer.write(req);
    node.waitset().wait(std::chrono::milliseconds(200));
    for (const auto& a : acks.take_all()) {
      if (!a.valid || a.sample.request != req.request)
        continue;
      fmt::print("{}: {}\n", a.sample.accepted ? "taken" : "refused", a.sample.message);
      return a.sample.accepted ? 0 : 1;
    }
  }
  spdlog::error("rig {}: no clock answered within {} s", node.rig(), timeout_s);
  return 3;
}

int watch_roster(NodeRuntime& node, const std::string& wait_member, const std::string& wait_gone,
                 double timeout_s) {
  Reader<hydestoc_msg_Roster> rosters(node.participant());
  node.waitset().attach(rosters.condition());
  const auto deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(timeout_s));
  while (Clock::now() < deadline && !node.stop().requested()) {
    node.waitset().wait(deadline - Clock::now());
    for (const auto& r : rosters.take_all()) {
      if (!r.valid)
        continue;
      bool has = false, gone = true;
      std::string names;
      for (std::uint32_t i = 0; i < member_count(r.sample); ++i) {
        names += fmt::format("{}{}", names.empty() ? "" : " ", r.sample.members[i]);
        has = has || wait_member == r.sample.members[i];
        gone = gone && wait_gone != r.sample.members[i];
      }
      if ((wait_member.empty() || has) && (wait_gone.empty() || gone)) {
        fmt::print("roster v{}: {}\n", r.sample.version, names);
        return 0;
      }
    }
  }
  spdlog::error("rig {}: the roster did not show what was asked within {} s", node.rig(),
                timeout_s);
  return 3;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Sends live changes to a running rig, or watches its roster.", "hydestoc-ctl");
  std::uint32_t rig = 0;
  std::string change_text, wait_member, wait_gone;
  std::int64_t at_step = -1, from_episode = -1;
  bool roster = false;
  double timeout_s = 10.0;
  app.add_option("--rig", rig, "rig id, 0..230")->check(CLI::Range(0, 230))->capture_default_str();
  app.add_option(
      "--change", change_text,
      "rule=RULE (a source, e.g. pid; hydestoc; UPPER/LOWER), h_switch_m=M, tvc=on|off, joined by "
      "'+' (the clock refuses a source its rig lacks)");
  app.add_option("--at-step", at_step, "apply at this step of every episode")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--from-episode", from_episode, "apply from this episode on")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--roster", roster, "print the roster (and wait as asked)");
  app.add_option("--wait-member", wait_member, "with --roster: wait until NAME is listed");
  app.add_option("--wait-gone", wait_gone, "with --roster: wait until NAME is no longer listed");
  app.add_option("--timeout", timeout_s, "seconds to wait for an answer")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  return run_tool(app, argc, argv, [&] {
    if (roster == !change_text.empty()) {
      throw InputError("expected exactly one of --change and --roster");
    }
    if (at_step >= 0 && from_episode >= 0) {
      throw InputError("--at-step and --from-episode: expected one or neither, got both");
    }
    const ArbiterChange change = roster ? ArbiterChange{} : parse_change(change_text, "--change");
    NodeRuntime node(rig);
    return roster ? watch_roster(node, wait_member, wait_gone, timeout_s)
                  : send_change(node, change, at_step, from_episode, timeout_s);
  });
}
