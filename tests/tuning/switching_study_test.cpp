// The switching-altitude study: one campaign per (TVC, h_switch) on the
// same seeds, the tests over them, the optimum named, and bad lists refused
// with nothing written.

#include "tuning/study/switching_study.h"

#include <gtest/gtest.h>

#include "components/ddpg/policy.h"
#include "sim/base/input_error.h"
#include "tests/test_support.h"

namespace hydestoc {
namespace {

SwitchingStudyOptions tiny(const std::filesystem::path& out) {
  SwitchingStudyOptions o;
  o.campaign.settings_files[kDdpgSource] =
      shipped_config_dir() / "policies" / "ddpg-reference.json";
  o.campaign.episodes = 6;
  o.campaign.seed = 3;
  o.campaign.out = out;
  o.h_switch_m = {2.0, 8.0};
  o.tvc = {"on", "off"};
  return o;
}

TEST(SwitchingStudy, RunsEveryConfigurationOnTheSameSeedsAndNamesAnOptimum) {
  const auto dir = testing::temp_dir("hswitch");
  const SwitchingStudy study = run_switching_study(tiny(dir / "study"));
  ASSERT_EQ(study.groups.size(), 4u);
  ASSERT_EQ(study.analyses.size(), 2u);
  for (const SwitchingGroup& g : study.groups)
    EXPECT_EQ(g.summary.episodes, 6u);
  EXPECT_EQ(study.groups[1].h_switch_m, 8.0);
  EXPECT_EQ(study.groups[2].tvc, "off");
  for (const SwitchingAnalysis& a : study.analyses) {
    EXPECT_TRUE(a.best_h_switch_m == 2.0 || a.best_h_switch_m == 8.0);
    EXPECT_FALSE(a.reason.empty());
  }
  for (const char* f :
       {"study.csv", "study.txt", "tvc-on/h-2/episodes.csv", "tvc-off/h-8/summary.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / "study" / f)) << f;
  std::filesystem::remove_all(dir);
}

TEST(SwitchingStudy, RefusesBadListsAndWritesNothing) {
  const auto dir = testing::temp_dir("hswitch-bad");
  SwitchingStudyOptions o = tiny(dir / "study");
  o.h_switch_m.clear();
  EXPECT_THROW(run_switching_study(o), InputError);
  o.h_switch_m = {2.0, 2.0};
  EXPECT_THROW(run_switching_study(o), InputError);
  o.h_switch_m = {-1.0};
  EXPECT_THROW(run_switching_study(o), InputError);
  o = tiny(dir / "study");
  o.tvc = {"sideways"};
  EXPECT_THROW(run_switching_study(o), InputError);
  EXPECT_FALSE(std::filesystem::exists(dir / "study"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hydestoc
