// A paced campaign's account of time: a step complete after its release
// plus the budget is an overrun, the histograms hold every step, and the
// timing files of several rigs merge into one account (refused when they
// are not one campaign's).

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

TEST(StepTiming, RowsSayWhichStepsOverran) {
  StepTiming timing = paced({1ms, 5ms});
  EXPECT_EQ(timing.take_rows(), "0,0,50.0,1000.0,0\n0,1,50.0,5000.0,1\n");
  EXPECT_EQ(timing.take_rows(), "");
}

TEST(StepTiming, RigsMergeIntoOneAccount) {
  StepTiming whole = paced({1ms, 5ms, 2ms, 6ms});
  StepTiming first = paced({1ms, 5ms});
  const StepTiming second = paced({2ms, 6ms});
  first.merge(second.json(1.0, "wait"), "second/timing.json");
  EXPECT_EQ(first.json(1.0, "wait"), whole.json(1.0, "wait"));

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
