// Bad input on the wire: the dynamics node refuses and counts an actuator
// command that is not finite, out of range, of another episode or of a
// stale step, and never applies it; a good one from a participant that is
// not the roster's arbiter is never applied either; a good one from the
// arbiter is applied at once. A Tick for too many steps is refused; one
// for two steps is the go for both, and the dynamics reports the second
// only. A guidance source does no step of a Tick that lists another
// member as the source's. These tests play the clock (they admit the node
// to a roster) and the node's neighbour against a real hydestoc-dynamics
// and hydestoc-pid.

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
    p_.emplace(kRig);
    ws_.emplace(*p_);
    rosters_.emplace(*p_);
    starts_.emplace(*p_);
    ticks_.emplace(*p_);
  }
  void TearDown() override {
    if (child_ > 0) {
      kill(child_, SIGTERM);
      int status = 0;
      waitpid(child_, &status, 0);
    }
    std::filesystem::remove_all(dir_);
  }
  /// Starts the node `binary` (of build/components) on the rig, logging to log_.
  void start_node(const std::string& binary) {
    log_ = dir_ / (binary + ".log");
    child_ = fork();
    if (child_ == 0) {
      const std::string bin = std::string(HYDESTOC_BIN_DIR) + "/" + binary;
      execl(bin.c_str(), bin.c_str(), "--rig", "206", "--log-file", log_.c_str(), "--log-level",
            "info", static_cast<char*>(nullptr));
      _exit(127);
    }
  }
  /// Plays the clock: waits for the node's Hello, then admits it as
  /// `node_role` with this test's participant as `own_role`, and starts
  /// episode 0. The node's member name; "" if it never announced itself.
  std::string admit_and_start(const char* node_role, const char* own_role) {
    Reader<hydestoc_msg_Hello> hellos(*p_);
    std::string member;
    std::optional<ParticipantKey> node;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (member.empty() && std::chrono::steady_clock::now() < deadline) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      for (const auto& h : hellos.take_all()) {
        if (h.valid && !h.sample.leaving) {
          member = h.sample.member;
          node = hellos.writer_participant(h.writer);
        }
      }
    }
    if (member.empty() || !node)
      return "";
    hydestoc_msg_Roster roster{};
    roster.rig = kRig;
    roster.campaign = kCampaign;
    roster.version = 1;
    roster.count = 2;
    copy_text(roster.members[0], member);
    copy_text(roster.roles[0], node_role);
    copy_text(roster.participants[0], participant_text(*node));
    copy_text(roster.members[1], std::string(own_role) + "-test");
    copy_text(roster.roles[1], own_role);
    copy_text(roster.participants[1], participant_text(p_->key()));
    rosters_->write(roster);
    hydestoc_msg_EpisodeStart start{};
    start.rig = kRig;
    start.campaign = kCampaign;
    copy_text(start.scenario, "calm");
    copy_text(start.wind, "none");
    starts_->write(start);
    return member;
  }
  std::string log_text() const {
    std::ifstream in(log_);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }

  std::filesystem::path dir_, log_;
  pid_t child_ = 0;
  // This test's participant, the clock's writers (they live as long as the
  // node's campaign: a member whose clock has gone stops on it).
  std::optional<Participant> p_;
  std::optional<WaitSet> ws_;
  std::optional<Writer<hydestoc_msg_Roster>> rosters_;
  std::optional<Writer<hydestoc_msg_EpisodeStart>> starts_;
  std::optional<Writer<hydestoc_msg_Tick>> ticks_;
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

/// The steps of this campaign's samples that `reader` takes, in order,
/// until one of step `last` (or 10 s).
template <typename T>
std::vector<std::int64_t> steps_through(Reader<T>& reader, std::int64_t last) {
  std::vector<std::int64_t> steps;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while ((steps.empty() || steps.back() != last) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    for (const auto& t : reader.take_all()) {
      if (t.valid && t.sample.campaign == kCampaign)
        steps.push_back(t.sample.step);
    }
  }
  return steps;
}

TEST_F(WireRefusal, BadCommandsAreRefusedCountedAndNeverApplied) {
  Participant& p = *p_;
  WaitSet& ws = *ws_;
  Writer<hydestoc_msg_Tick>& ticks = *ticks_;
  Writer<hydestoc_msg_ActuatorCommand> commands(p);
  Reader<hydestoc_msg_VehicleState> states(p);
  Reader<hydestoc_msg_StepDone> dones(p);
  ws.attach(states.condition());

  start_node("hydestoc-dynamics");
  // The node as the dynamics, this test's participant as the arbiter.
  ASSERT_FALSE(admit_and_start("dynamics", "arbiter").empty()) << "hydestoc-dynamics did not join";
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
  EXPECT_EQ(steps_through(dones, 1), (std::vector<std::int64_t>{-1, 1}));
  const std::string log = log_text();
  EXPECT_NE(log.find("(4 so far)"), std::string::npos) << log;
  EXPECT_NE(log.find("refused a Tick for 64 more steps (at most 63)"), std::string::npos) << log;
}

TEST_F(WireRefusal, AGuidanceSourceStartsAtTheFirstTickThatListsIt) {
  // A process swapped in gets the last Ticks sent, for the process it
  // replaces: it does no step of those.
  Writer<hydestoc_msg_Measurement> measurements(*p_);
  Reader<hydestoc_msg_StepDone> dones(*p_);
  Reader<hydestoc_msg_GuidanceCommand> commands(*p_);
  start_node("hydestoc-pid");
  const std::string member = admit_and_start("guidance", "sensor");
  ASSERT_FALSE(member.empty()) << "hydestoc-pid did not join";
  ASSERT_EQ(steps_through(dones, -1), (std::vector<std::int64_t>{-1}))
      << "hydestoc-pid did not start the episode";

  auto go = [&](std::int64_t step, const std::string& serving) {
    hydestoc_msg_Measurement m{};
    m.rig = kRig;
    m.campaign = kCampaign;
    m.step = step;
    m.y_m = 10.0;
    m.vy_mps = -2.0;
    measurements.write(m);
    hydestoc_msg_Tick t{};
    t.rig = kRig;
    t.campaign = kCampaign;
    t.step = step;
    t.source_count = 1;
    copy_text(t.sources[0], "pid");
    copy_text(t.source_members[0], serving);
    ticks_->write(t);
  };
  go(0, "pid-replaced");  // the source's member before this one
  go(1, member);
  EXPECT_EQ(steps_through(commands, 1), (std::vector<std::int64_t>{1}));
}

}  // namespace
}  // namespace hydestoc::bus
