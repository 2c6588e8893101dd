// The trainer: the same seed gives the same policy, bit for bit; its files
// are written; the untrained-to-trained path loads in the local rig.

#include "tuning/trainer.h"

#include <gtest/gtest.h>

#include "components/ddpg/policy.h"
#include "components/ddpg/reward_shaping.h"
#include "tests/test_support.h"

namespace hydestoc {
namespace {

TrainerSettings tiny() {
  TrainerSettings s = trainer_profile("small");
  s.agent.actor_hidden = {16, 16};
  s.agent.critic_hidden = {16, 16};
  s.episodes = 6;
  s.max_steps = 120;
  s.standardisation_episodes = 2;
  s.validate_every = 3;
  s.validation_episodes = 2;
  s.seed = 5;
  return s;
}

TEST(Trainer, SameSeedGivesTheSamePolicyBitForBit) {
  const auto dir = testing::temp_dir("train");
  CampaignOptions o;
  o.out = "unused";
  const RigSetup setup = make_rig_setup(o);
  const RewardShaping rsf = load_reward_shaping(shipped_config_dir() / "rsf" / "reference.yaml");
  train(setup, rsf, tiny(), dir / "a", "test");
  train(setup, rsf, tiny(), dir / "b", "test");
  const Policy a = load_policy(dir / "a" / "policy.json");
  const Policy b = load_policy(dir / "b" / "policy.json");
  for (std::size_t l = 0; l < a.actor.layers().size(); ++l) {
    EXPECT_EQ(a.actor.layers()[l].w, b.actor.layers()[l].w);
    EXPECT_EQ(a.actor.layers()[l].b, b.actor.layers()[l].b);
  }
  EXPECT_EQ(a.state_mean, b.state_mean);
  EXPECT_EQ(a.state_std, b.state_std);
  EXPECT_TRUE(std::filesystem::exists(dir / "a" / "train.csv"));
  EXPECT_TRUE(std::filesystem::exists(dir / "a" / "validation.csv"));
  // Another seed trains another policy.
  TrainerSettings other = tiny();
  other.seed = 6;
  train(setup, rsf, other, dir / "c", "test");
  EXPECT_NE(load_policy(dir / "c" / "policy.json").actor.layers()[0].w, a.actor.layers()[0].w);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hydestoc
