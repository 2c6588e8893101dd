// A paced campaign's account of time: a step complete after its release
// plus the budget is an overrun, the histograms hold every step, each
// member's execution times are one histogram per member and a column of
// the rows, and the timing files of several rigs merge into one account
// (refused when they are not one campaign's).

#include "components/campaign/step_timing.h"

#include <gtest/gtest.h>

#include "sim/base/input_error.h"

namespace hydestoc {
namespace {

using namespace std::chrono_literals;
using Clock = StepTiming::Clock;

const Clock::time_point kStart = Clock::time_point{} + 100s;

/// Steps released on time every 16 ms, each complete `took` after release.
StepTiming paced(const std::vector<std::chrono::microseconds>& took) {
  StepTiming timing(4ms);
  timing.keep_rows();
  for (std::size_t k = 0; k < took.size(); ++k) {
    const Clock::time_point release = kStart + k * 16ms;
    timing.released(0, static_cast<std::int64_t>(k), release, release + 50us);
    timing.completed(release + took[k]);
  }
  return timing;
}

TEST(StepTiming, AStepCompleteAfterItsBudgetIsAnOverrun) {
  const StepTiming timing = paced({1ms, 3999us, 4001us, 9ms});
  EXPECT_EQ(timing.steps(), 4u);
  EXPECT_EQ(timing.overruns(), 2u);
  EXPECT_DOUBLE_EQ(timing.latency().max(), 9000.0);
  EXPECT_DOUBLE_EQ(timing.jitter().max(), 50.0);
  EXPECT_EQ(timing.latency().quantile(0.25), 4000.0);  // 3999 us: its bin's upper edge
}

TEST(StepTiming, RowsSayWhichStepsOverranAndWhatEachMemberTook) {
  StepTiming timing = paced({1ms, 5ms});
  EXPECT_EQ(timing.rows_csv(),
            "episode,step,release_jitter_us,completion_latency_us,overrun\n"
            "0,0,50.0,1000.0,0\n0,1,50.0,5000.0,1\n");
  // A member's column is empty where its batch never came.
  timing.execution().expect("guidance:pid");
  timing.execution().add("sensor", 0, 1, 12.5);
  EXPECT_EQ(timing.rows_csv(),
            "episode,step,release_jitter_us,completion_latency_us,overrun,exec_guidance_pid_us,"
            "exec_sensor_us\n0,0,50.0,1000.0,0,,\n0,1,50.0,5000.0,1,,12.5\n");
}

TEST(StepTiming, EachMemberHasAHistogramAndTheWorstIsInTheLine) {
  StepTiming timing = paced({1ms});
  ExecutionAccount& execution = timing.execution();
  EXPECT_NE(timing.text().find("no execution times"), std::string::npos);
  execution.expect("wind");
  for (std::int64_t k = 0; k < 1000; ++k) {
    execution.add("dynamics", 0, k, 30.0);
    execution.add("sensor", 0, k, k >= 990 ? 200.0 : 5.0);  // the worst p99.9
  }
  for (std::int64_t k = 0; k < 2000; ++k)
    execution.add("clock", 0, k, k == 1999 ? 900.0 : 5.0);  // the largest, once
  const nlohmann::ordered_json j = timing.json(1.0, "wait")["execution"];
  EXPECT_EQ(j["wind"]["n"], 0u);  // expected, none came
  EXPECT_EQ(j["dynamics"]["n"], 1000u);
  EXPECT_EQ(j["dynamics"]["p50_us"], 40.0);  // 30 us: its bin's upper edge
  EXPECT_EQ(j["clock"]["max_us"], 900.0);
  EXPECT_EQ(execution.count("sensor"), 1000u);
  EXPECT_NE(timing.text().find("execution p99.9 sensor 210 us, max clock 900 us"),
            std::string::npos)
      << timing.text();
}

TEST(StepTiming, RigsMergeIntoOneAccount) {
  StepTiming whole = paced({1ms, 5ms, 2ms, 6ms});
  StepTiming first = paced({1ms, 5ms});
  const StepTiming second = paced({2ms, 6ms});
  first.merge(second.json(1.0, "wait"), "second/timing.json");
  EXPECT_EQ(first.json(1.0, "wait"), whole.json(1.0, "wait"));

  // With the members' execution times: each member's histograms add up.
  first.execution().add("sensor", 0, 0, 10.0);
  StepTiming third = paced({});
  third.execution().add("sensor", 1, 0, 20.0);
  third.execution().add("guidance:mpc", 1, 0, 900.0);
  first.merge(third.json(1.0, "wait"), "third/timing.json");
  EXPECT_EQ(first.execution().count("sensor"), 2u);
  EXPECT_EQ(first.execution().count("guidance:mpc"), 1u);
  // An older clock's file, without them, adds none.
  nlohmann::json old = second.json(1.0, "wait");
  old.erase("execution");
  first.merge(old, "old/timing.json");
  EXPECT_EQ(first.steps(), 6u);
  EXPECT_EQ(first.execution().count("sensor"), 2u);
  nlohmann::json bad = third.json(1.0, "wait");
  bad["execution"]["sensor"]["n"] = 3;
  EXPECT_THROW(first.merge(bad, "bad/timing.json"), InputError);
  bad["execution"] = 7;
  EXPECT_THROW(first.merge(bad, "bad/timing.json"), InputError);

  StepTiming other_budget(8ms);
  EXPECT_THROW(other_budget.merge(second.json(1.0, "wait"), "second/timing.json"), InputError);
  nlohmann::json cut = second.json(1.0, "wait");
  cut["release_jitter"]["n"] = 7;
  EXPECT_THROW(first.merge(cut, "cut/timing.json"), InputError);
  nlohmann::json below = second.json(1.0, "wait");
  below["completion_latency"]["bins"][0][0] = -10.0;
  EXPECT_THROW(first.merge(below, "below/timing.json"), InputError);
}

}  // namespace
}  // namespace hydestoc
