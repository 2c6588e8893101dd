// Bad input on the wire: the dynamics node refuses and counts an actuator
// command that is not finite, out of range, of another episode or of a
// stale step, and never applies it; a good one from a participant that is
// not the roster's arbiter is never applied either; a good one from the
// arbiter is applied at once. A Tick for too many steps is refused; one
// for two steps is the go for both, and the dynamics reports the second
// only. This test plays the clock (it admits the node to its roster) and
// the arbiter against a real hydestoc-dynamics.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>
#include <vector>

#include "components/bus/convert.h"
#include "components/bus/dds.h"
#include "components/bus/topic_traits.h"
#include "tests/test_support.h"

namespace hydestoc::bus {
namespace {

constexpr std::uint32_t kRig = 206;
constexpr std::uint32_t kCampaign = 77;

class WireRefusal : public ::testing::Test {
 protected:
  void SetUp() override {
    ensure_loopback_config();
    dir_ = testing::temp_dir("wire");
    log_ = dir_ / "dynamics.log";
    child_ = fork();
    if (child_ == 0) {
      const std::string bin = std::string(HYDESTOC_BIN_DIR) + "/hydestoc-dynamics";
      execl(bin.c_str(), bin.c_str(), "--rig", "206", "--log-file", log_.c_str(), "--log-level",
            "info", static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  void TearDown() override {
    kill(child_, SIGTERM);
    int status = 0;
    waitpid(child_, &status, 0);
    std::filesystem::remove_all(dir_);
  }
  std::string log_text() const {
    std::ifstream in(log_);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

  std::filesystem::path dir_, log_;
  pid_t child_ = 0;
};

/// Waits up to `timeout` for a VehicleState of `step`.
std::optional<hydestoc_msg_VehicleState> state_of(Reader<hydestoc_msg_VehicleState>& reader,
                                                  WaitSet& ws, std::int64_t step,
                                                  std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    ws.wait(std::chrono::milliseconds(50));
    for (const auto& t : reader.take_all()) {
      if (t.valid && t.sample.campaign == kCampaign && t.sample.step == step)
        return t.sample;
    }
  }
  return std::nullopt;
}

TEST_F(WireRefusal, BadCommandsAreRefusedCountedAndNeverApplied) {
  Participant p(kRig);
  WaitSet ws(p);
  Writer<hydestoc_msg_Roster> rosters(p);
  Writer<hydestoc_msg_EpisodeStart> starts(p);
  Writer<hydestoc_msg_Tick> ticks(p);
  Writer<hydestoc_msg_ActuatorCommand> commands(p);
  Reader<hydestoc_msg_VehicleState> states(p);
  Reader<hydestoc_msg_Hello> hellos(p);
  Reader<hydestoc_msg_StepDone> dones(p);
  ws.attach(states.condition());
  ws.attach(hellos.condition());

  // Wait for the node to announce itself, admit it, then start an episode.
  std::string member;
  std::optional<ParticipantKey> dynamics;
  for (int i = 0; i < 200 && member.empty(); ++i) {
    ws.wait(std::chrono::milliseconds(50));
    for (const auto& h : hellos.take_all()) {
      if (h.valid && !h.sample.leaving) {
        member = h.sample.member;
        dynamics = hellos.writer_participant(h.writer);
      }
    }
  }
  ASSERT_FALSE(member.empty()) << "hydestoc-dynamics did not join";
  ASSERT_TRUE(dynamics);
  // The roster: the node as the dynamics, this test's participant as the arbiter.
  hydestoc_msg_Roster roster{};
  roster.rig = kRig;
  roster.campaign = kCampaign;
  roster.version = 1;
  roster.count = 2;
  copy_text(roster.members[0], member);
  copy_text(roster.roles[0], "dynamics");
  copy_text(roster.participants[0], participant_text(*dynamics));
  copy_text(roster.members[1], "arbiter-test");
  copy_text(roster.roles[1], "arbiter");
  copy_text(roster.participants[1], participant_text(p.key()));
  rosters.write(roster);
  hydestoc_msg_EpisodeStart start{};
  start.rig = kRig;
  start.campaign = kCampaign;
  copy_text(start.scenario, "calm");
  copy_text(start.wind, "none");
  starts.write(start);
  ASSERT_TRUE(state_of(states, ws, 0, std::chrono::seconds(10))) << "no initial state";

  hydestoc_msg_Tick tick{};
  tick.rig = kRig;
  tick.campaign = kCampaign;
  tick.step = 0;
  tick.more_steps = hydestoc_msg_kMaxMoreSteps + 1;  // refused
  ticks.write(tick);
  tick.more_steps = 1;  // the go for steps 0 and 1
  ticks.write(tick);

  auto command = [&](double fe, std::uint32_t episode, std::int64_t step) {
    hydestoc_msg_ActuatorCommand c{};
    c.rig = kRig;
    c.campaign = kCampaign;
    c.episode = episode;
    c.step = step;
    c.valid = true;
    c.fe = fe;
    commands.write(c);
  };
  command(std::nan(""), 0, 0);  // not finite
  command(3.0, 0, 0);           // out of range
  command(0.5, 5, 0);           // another episode
  command(0.5, 0, -1);          // a stale step
  // Good, but from a participant that is not the roster's arbiter.
  Participant impostor(kRig);
  Writer<hydestoc_msg_ActuatorCommand> forged(impostor);
  hydestoc_msg_ActuatorCommand c{};
  c.rig = kRig;
  c.campaign = kCampaign;
  c.valid = true;
  c.fe = 0.5;
  forged.write(c);
  EXPECT_FALSE(state_of(states, ws, 1, std::chrono::milliseconds(1500)))
      << "a refused command was applied";

  command(1.0, 0, 0);  // good: full throttle for one step
  const std::optional<hydestoc_msg_VehicleState> next =
      state_of(states, ws, 1, std::chrono::seconds(10));
  ASSERT_TRUE(next) << "the good command was not applied";
  EXPECT_GT(next->vy_mps, 0.0);  // full thrust beats gravity
  command(1.0, 0, 1);            // step 1: the same Tick is its go
  EXPECT_TRUE(state_of(states, ws, 2, std::chrono::seconds(10))) << "step 1 was not flown";
  // The dynamics reports the Tick's last step only: StepDone(1), not (0).
  std::vector<std::int64_t> reported;
  for (int i = 0; i < 40 && (reported.empty() || reported.back() < 1); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    for (const auto& d : dones.take_all()) {
      if (d.valid && d.sample.campaign == kCampaign)
        reported.push_back(d.sample.step);
    }
  }
  EXPECT_EQ(reported, (std::vector<std::int64_t>{-1, 1}));
  const std::string log = log_text();
  EXPECT_NE(log.find("(4 so far)"), std::string::npos) << log;
  EXPECT_NE(log.find("refused a Tick for 64 more steps (at most 63)"), std::string::npos) << log;
}

}  // namespace
}  // namespace hydestoc::bus
