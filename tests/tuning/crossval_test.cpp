// Cross-validation: each agent's flights are scored under every RSF; the
// same agent twice scores alike; each flies as it was trained; bad lists and
// files are refused.

#include "tuning/ga/crossval.h"

#include <gtest/gtest.h>

#include "components/campaign/campaign.h"
#include "components/ddpg/policy.h"
#include "components/ddpg/reward_shaping.h"
#include "sim/base/input_error.h"
#include "tests/test_support.h"
#include "tuning/training/action_repeat.h"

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

TEST(Crossval, FliesEachPolicyAsItWasTrained) {
  // ddpg-precise holds each action for 4 steps and flies fe <= 0 as the
  // engine's pulses: its test landings are the training environment's
  // flights of it with both, to the bit. Flown every step these five would
  // score a mean miss + |td_vy| 0.016 lower, without the pulses 0.10 higher.
  const auto policy_file = shipped_config_dir() / "policies" / "ddpg-precise.json";
  Policy policy = load_policy(policy_file);
  ASSERT_EQ(policy.action_repeat, 4);
  ASSERT_TRUE(policy.engine_pulses);
  CampaignOptions c;
  c.out = "unused";
  c.side_modulation = "sigma-delta";
  const RigSetup setup = make_rig_setup(c);
  CrossvalOptions o;
  o.policies = {policy_file};
  o.rsfs = {shipped_config_dir() / "rsf" / "reference.yaml"};
  o.landings = 5;
  o.seed = 5;
  const CrossvalResult r = run_crossval(setup, o);
  LandingEnv control_env(setup, load_reward_shaping(o.rsfs[0]), o.tvc, true);
  ActionRepeat env(control_env, ActionSchedule{4});
  double precision_error = 0.0;
  for (int e = 0; e < o.landings; ++e) {
    Eigen::VectorXf f = env.reset(crossval_landing_seed(o.seed), std::uint64_t(e));
    for (EnvStep step; !step.done; f = step.features)
      step = env.step(policy.act(f));
    precision_error += env.score().precision_error / o.landings;
  }
  EXPECT_EQ(r.precision_error[0], precision_error);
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
