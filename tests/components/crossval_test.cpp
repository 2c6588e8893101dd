// Cross-validation: each agent's flights are scored under every RSF; the
// same agent twice scores alike; bad lists and files are refused.

#include "tuning/crossval.h"

#include <gtest/gtest.h>

#include "components/rig/campaign.h"
#include "sim/base/input_error.h"
#include "tests/test_support.h"

namespace hydestoc {
namespace {

TEST(Crossval, ScoresEveryAgentUnderEveryRsfAndNamesTheBest) {
  const auto dir = testing::temp_dir("crossval");
  const auto policy = shipped_config_dir() / "policies" / "ddpg-reference.json";
  std::filesystem::copy_file(policy, dir / "twin.json");
  CrossvalOptions o;
  o.policies = {policy, dir / "twin.json"};
  o.rsfs = {shipped_config_dir() / "rsf" / "reference.yaml",
            shipped_config_dir() / "rsf" / "angle-and-thrust.yaml"};
  o.landings = 3;
  CampaignOptions c;
  c.out = "unused";
  const CrossvalResult r = run_crossval(make_rig_setup(c), o);
  ASSERT_EQ(r.mean_return.size(), 2u);
  ASSERT_EQ(r.mean_return[0].size(), 2u);
  EXPECT_EQ(r.agents[1], "twin");
  EXPECT_EQ(r.mean_return[0], r.mean_return[1]);        // the same policy flies the same
  EXPECT_NE(r.mean_return[0][0], r.mean_return[0][1]);  // other RSFs score otherwise
  EXPECT_EQ(r.landed[0], 3);
  EXPECT_EQ(r.best_agent, 0u);
  write_crossval(r, dir / "out", false);
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "crossval.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "out" / "crossval.txt"));
  std::filesystem::remove_all(dir);
}

TEST(Crossval, RefusesEmptyListsAndBadFiles) {
  CampaignOptions c;
  c.out = "unused";
  const RigSetup setup = make_rig_setup(c);
  CrossvalOptions o;
  o.rsfs = {shipped_config_dir() / "rsf" / "reference.yaml"};
  EXPECT_THROW(run_crossval(setup, o), InputError);
  o.policies = {"/no/such/policy.json"};
  EXPECT_THROW(run_crossval(setup, o), InputError);
  o.policies = {shipped_config_dir() / "policies" / "ddpg-reference.json"};
  o.rsfs.clear();
  EXPECT_THROW(run_crossval(setup, o), InputError);
}

}  // namespace
}  // namespace hydestoc
