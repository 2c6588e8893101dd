// The clock's Ticks, in one process: a Tick from each step with a live
// change and after the most steps a Tick carries, paced steps released on
// time one Tick each, ticking ahead only when nothing keeps it back, a
// ticked step keeping the change it was ticked with, and the first step
// not ticked yet.

#include "components/clock/tick_planner.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <vector>

namespace hydestoc {
namespace {

using namespace std::chrono_literals;
using Clock = TickPlanner::Clock;
using Ticks = std::vector<std::string>;

// Steps of half a second: paced at twice real time, one every 250 ms.
constexpr TickPacing kFlatOut{
    .step_s = 0.5, .realtime_factor = 0.0, .steps_per_tick = 8, .max_more_steps = 63};
constexpr TickPacing kPaced{
    .step_s = 0.5, .realtime_factor = 2.0, .steps_per_tick = 8, .max_more_steps = 63};

ArbiterChange h_switch(double m) {
  ArbiterChange c;
  c.h_switch_m = m;
  return c;
}

ArbiterChange tvc_off() {
  ArbiterChange c;
  c.tvc = false;
  return c;
}

/// Each Tick as "FIRST..LAST", and " CHANGE" if it carries one.
Ticks described(const std::vector<PlannedTick>& ticks) {
  Ticks out;
  for (const PlannedTick& t : ticks) {
    std::string text = fmt::format("{}..{}", t.step, t.step + t.more_steps);
    if (t.change)
      text += fmt::format(" {}", change_text(*t.change));
    out.push_back(text);
  }
  return out;
}

class TickPlannerTest : public ::testing::Test {
 protected:
  /// A planner whose schedule is `scheduled`, which a test may grow.
  TickPlanner planner(TickPacing pacing) {
    TickPlanner p(pacing, [this](std::int64_t step) -> std::optional<ArbiterChange> {
      const auto c = scheduled.find(step);
      return c == scheduled.end() ? std::nullopt : std::optional(c->second);
    });
    p.start_episode();
    p.release_from(episode_start);
    return p;
  }

  const Clock::time_point episode_start = Clock::time_point{} + 100s;
  std::map<std::int64_t, ArbiterChange> scheduled;  ///< step -> change, the episode flown
};

TEST_F(TickPlannerTest, ATickStartsAtEachStepWithALiveChange) {
  scheduled[0] = tvc_off();
  scheduled[3] = h_switch(5);
  scheduled[8] = h_switch(7);
  TickPlanner p = planner(kFlatOut);
  EXPECT_EQ(described(p.tick(0)), (Ticks{"0..2 tvc=off", "3..7 h_switch_m=5"}));
  EXPECT_EQ(described(p.tick_ahead(0, {})), (Ticks{"8..15 h_switch_m=7"}));
}

TEST_F(TickPlannerTest, ATickIsTheGoForAtMostMaxMoreStepsAfterItsFirst) {
  TickPacing pacing = kFlatOut;
  pacing.max_more_steps = 2;
  EXPECT_EQ(described(planner(pacing).tick(0)), (Ticks{"0..2", "3..5", "6..7"}));
  // A change starts a Tick, and the count over.
  scheduled[2] = h_switch(5);
  EXPECT_EQ(described(planner(pacing).tick(0)), (Ticks{"0..1", "2..4 h_switch_m=5", "5..7"}));
  // The wire's limit: one Tick is the go for 64 steps, and the next for the next 64.
  scheduled.clear();
  pacing = {.step_s = 0.5, .realtime_factor = 0.0, .steps_per_tick = 64, .max_more_steps = 63};
  TickPlanner p = planner(pacing);
  EXPECT_EQ(described(p.tick(0)), (Ticks{"0..63"}));
  EXPECT_EQ(described(p.tick_ahead(0, {})), (Ticks{"64..127"}));
}

TEST_F(TickPlannerTest, PacedStepsAreReleasedOnTimeOneTickEach) {
  TickPlanner p = planner(kPaced);
  EXPECT_EQ(p.release_time(0), episode_start);
  EXPECT_EQ(p.release_time(1), episode_start + 250ms);
  EXPECT_EQ(p.release_time(40), episode_start + 10s);
  EXPECT_EQ(described(p.tick(0)), (Ticks{"0..0"}));
  EXPECT_TRUE(p.tick_ahead(0, {}).empty()) << "a paced step waits for its release time";
  EXPECT_TRUE(p.awaits_go(1));
  EXPECT_EQ(described(p.tick(1)), (Ticks{"1..1"}));
  // The next episode's steps are released from its own step -1 barrier.
  p.start_episode();
  p.release_from(episode_start + 1min);
  EXPECT_EQ(p.release_time(2), episode_start + 1min + 500ms);
  // Flat out, a step goes once the one before is done.
  EXPECT_FALSE(planner(kFlatOut).release_time(2).has_value());
}

TEST_F(TickPlannerTest, TicksAheadOnlyWhileTheEpisodeGoesOnAndNoMemberWaitsToJoin) {
  TickPlanner p = planner(kFlatOut);
  EXPECT_EQ(described(p.tick(0)), (Ticks{"0..7"}));
  EXPECT_TRUE(p.tick_ahead(0, {.episode_over = true, .admission_pending = false}).empty());
  EXPECT_TRUE(p.tick_ahead(0, {.episode_over = false, .admission_pending = true}).empty());
  EXPECT_TRUE(p.awaits_go(8)) << "nothing was ticked ahead";
  EXPECT_EQ(described(p.tick_ahead(0, {})), (Ticks{"8..15"}));
  EXPECT_TRUE(p.tick_ahead(0, {}).empty()) << "one Tick's steps ahead at most";
  // Step 8 has its go already; the steps after it go ahead while it runs.
  EXPECT_FALSE(p.awaits_go(8));
  EXPECT_TRUE(p.tick(8).empty());
  EXPECT_EQ(described(p.tick_ahead(8, {})), (Ticks{"16..23"}));
}

TEST_F(TickPlannerTest, ATickedStepKeepsItsChangeWhenTheScheduleGainsOneForIt) {
  scheduled[2] = h_switch(5);
  TickPlanner p = planner(kFlatOut);
  EXPECT_EQ(described(p.tick(0)), (Ticks{"0..1", "2..7 h_switch_m=5"}));
  // An operator's changes, scheduled after steps 0..7 were ticked.
  scheduled[2] = h_switch(9);
  scheduled[5] = tvc_off();
  scheduled[12] = tvc_off();
  EXPECT_EQ(change_text(p.change_at(2).value()), "h_switch_m=5");
  EXPECT_FALSE(p.change_at(5).has_value());
  EXPECT_EQ(change_text(p.change_at(12).value()), "tvc=off") << "step 12 is not ticked yet";
  // A roll call sends the Ticks again as they were.
  EXPECT_EQ(described(p.retick(0)), (Ticks{"0..1", "2..7 h_switch_m=5"}));
  EXPECT_EQ(described(p.tick_ahead(0, {})), (Ticks{"8..11", "12..15 tvc=off"}));
  EXPECT_EQ(described(p.retick(3)), (Ticks{"3..11", "12..15 tvc=off"}));
  // The next episode forgets what was ticked.
  p.start_episode();
  EXPECT_EQ(change_text(p.change_at(2).value()), "h_switch_m=9");
}

TEST_F(TickPlannerTest, NextStepIsTheFirstStepNotTicked) {
  TickPlanner p = planner(kFlatOut);
  EXPECT_EQ(p.next_step(), 0);
  EXPECT_TRUE(p.awaits_go(0));
  p.tick(0);
  EXPECT_EQ(p.next_step(), 8);
  p.tick_ahead(0, {});
  EXPECT_EQ(p.next_step(), 16);
  p.retick(3);
  EXPECT_EQ(p.next_step(), 16) << "a roll call ticks nothing new";
  p.start_episode();
  EXPECT_EQ(p.next_step(), 0);
}

TEST_F(TickPlannerTest, ATickIsTheGoForOneStepAtLeast) {
  TickPacing pacing = kFlatOut;
  pacing.steps_per_tick = 0;
  EXPECT_THROW(planner(pacing), std::invalid_argument);
}

}  // namespace
}  // namespace hydestoc
