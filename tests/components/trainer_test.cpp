// The trainer: it learns a small control task; the same seed gives the same
// policy, bit for bit; its files are written.

#include "tuning/trainer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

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

/// A 1-D point mass x'' = 2u (|u| <= 1, 20 steps per second) to bring to
/// rest at the origin from x0 in [-1, 1] within 5 s; the reward is minus
/// the squared distance and speed. Success: |x| and |v| under 0.1 at the end.
class PointMass final : public TrainingEnvironment {
 public:
  Eigen::VectorXf reset(std::uint64_t base_seed, std::uint64_t index) override {
    Rng rng(episode_seed(base_seed, index));
    x_ = rng.uniform(-1.0, 1.0);
    v_ = 0.0;
    k_ = 0;
    return features();
  }
  EnvStep step(const Eigen::VectorXf& action) override {
    const double u = std::clamp(static_cast<double>(action[0]), -1.0, 1.0);
    v_ += 2.0 * u * kDt;
    x_ += v_ * kDt;
    ++k_;
    EnvStep out;
    out.features = features();
    out.reward = -(x_ * x_ + 0.3 * v_ * v_);
    out.done = k_ == 100;  // a timeout: not terminal
    return out;
  }
  Score score() const override {
    const bool rest = std::abs(x_) < 0.1 && std::abs(v_) < 0.1;
    return {1.0 - std::min(1.0, std::abs(x_) + std::abs(v_)), rest, rest ? "rest" : "moving"};
  }

 private:
  static constexpr double kDt = 0.05;
  Eigen::VectorXf features() const {
    Eigen::VectorXf f = Eigen::VectorXf::Zero(kPolicyStateSize);
    f[0] = static_cast<float>(x_);
    f[1] = static_cast<float>(v_);
    return f;
  }
  double x_ = 0.0, v_ = 0.0;
  int k_ = 0;
};

TEST(Trainer, LearnsToBringAPointMassToRest) {
  const auto dir = testing::temp_dir("point-mass");
  TrainingJob job;
  job.settings = trainer_profile("small");
  TrainerSettings& s = job.settings;
  s.agent.actor_hidden = {32, 32};
  s.agent.critic_hidden = {32, 32};
  s.agent.actor_learning_rate = 1e-3;
  s.agent.tau = 0.01;
  s.episodes = 400;
  s.max_steps = 100;
  s.standardisation_episodes = 5;
  s.validate_every = 20;
  s.validation_episodes = 20;
  s.seed = 11;
  job.rsf = load_reward_shaping(shipped_config_dir() / "rsf" / "reference.yaml");
  job.dir = dir / "run";
  PointMass env;
  const TrainingOutcome o = train(job, env);
  // Doing nothing (u = 0) rests only the starts within 0.1 of the origin:
  // about 2 of 20, mean fitness about 0.5. The run is exact for its seed
  // (DDPG's curve here swings; the best validation is what is kept).
  EXPECT_GE(o.best_validation_landed, 18);
  EXPECT_GE(o.best_validation_fitness, 0.9);
  std::filesystem::remove_all(dir);
}

TEST(Trainer, SameSeedGivesTheSamePolicyBitForBit) {
  const auto dir = testing::temp_dir("train");
  CampaignOptions o;
  o.out = "unused";
  TrainingJob job;
  job.setup = make_rig_setup(o);
  job.rsf = load_reward_shaping(shipped_config_dir() / "rsf" / "reference.yaml");
  job.settings = tiny();
  job.trained_by = "test";
  job.dir = dir / "a";
  train(job);
  job.dir = dir / "b";
  train(job);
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
  job.settings.seed = 6;
  job.dir = dir / "c";
  train(job);
  EXPECT_NE(load_policy(dir / "c" / "policy.json").actor.layers()[0].w, a.actor.layers()[0].w);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hydestoc
