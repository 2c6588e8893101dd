// The trainer: it learns a small control task on most seeds (and a broken
// agent does not); the same seed gives the same policy, bit for bit; its
// files are written.

#include "tuning/training/trainer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <vector>

#include "components/ddpg/policy.h"
#include "components/ddpg/reward_shaping.h"
#include "sim/base/input_error.h"
#include "tests/test_support.h"
#include "tuning/training/action_repeat.h"
#include "tuning/training/landing_env.h"
#include "tuning/training/learning_check.h"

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

/// A training run's bits differ between builds and machines (docs/learning.md,
/// "What is bit-identical"), and a healthy trainer passes the learning bar on
/// most seeds but not all, so one seed proves nothing elsewhere: the test
/// trains kSeeds seeds and needs kPass of them to pass. Per-seed pass rates
/// measured with `hydestoc-learncheck --seeds 60` (seeds 1-60) on the
/// default, x86-64-v3 and x86-64-v4 builds: 56, 56 and 55 of 60, pooled
/// 167/180 = 0.93 (95 % lower bound 0.88). Fewer than 6 of 10 pass with
/// probability 3.5e-4 at p = 0.93 and 3.7e-3 at p = 0.88: the test's chance
/// of failing a healthy trainer on any build. The check does tell broken
/// agents: with gamma = 0 (a critic of the next reward only) 5 of 30 seeds
/// pass (a 10-seed check passes with probability 0.002), with the
/// critic frozen none do (the second test).
constexpr int kSeeds = 10;
constexpr int kPass = 6;

int passes(const TrainerSettings& s, const std::string& name) {
  const auto dir = testing::temp_dir(name);
  const std::vector<SeedResult> results =
      check_point_mass_learning(s, 1001, kSeeds, 2, dir, LearningBar{}, false);
  std::filesystem::remove_all(dir);
  return static_cast<int>(
      std::count_if(results.begin(), results.end(), [](const SeedResult& r) { return r.passed; }));
}

TEST(Trainer, LearnsToBringAPointMassToRestOnMostSeeds) {
  // Doing nothing (u = 0) rests about 2 of 20 validation starts, fitness
  // about 0.5: a seed passes at 18 of 20 and fitness 0.9.
  EXPECT_GE(passes(point_mass_settings(), "learn"), kPass);
}

TEST(Trainer, AgentWithAFrozenCriticFailsTheLearningCheck) {
  // The actor then climbs a random critic: the check must not pass it.
  TrainerSettings frozen = point_mass_settings();
  frozen.agent.critic_learning_rate = 1e-12;
  EXPECT_LT(passes(frozen, "frozen"), kPass);
}

/// A tiny landing training of the reference reward into `dir`.
TrainingJob tiny_job(const std::filesystem::path& dir) {
  CampaignOptions o;
  o.out = "unused";
  TrainingJob job;
  job.setup = make_rig_setup(o);
  job.rsf = load_reward_shaping(shipped_config_dir() / "rsf" / "reference.yaml");
  job.settings = tiny();
  job.trained_by = "test";
  job.dir = dir;
  return job;
}

TEST(Trainer, SameSeedGivesTheSamePolicyBitForBit) {
  const auto dir = testing::temp_dir("train");
  TrainingJob job = tiny_job(dir / "a");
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

/// The features after 40 steps of one held action, from episode 0 of seed 3.
Eigen::VectorXf after_held_action(const std::string& modulation, float fs, float fe = 0.6f,
                                  bool engine_pulses = false) {
  CampaignOptions o;
  o.out = "unused";
  o.side_modulation = modulation;
  const RigSetup setup = make_rig_setup(o);
  LandingEnv env(setup, load_reward_shaping(shipped_config_dir() / "rsf" / "reference.yaml"), true,
                 engine_pulses);
  Eigen::VectorXf features = env.reset(3, 0);
  Eigen::VectorXf action(3);
  action << fe, fs, 0.0f;
  for (int k = 0; k < 40; ++k)
    features = env.step(action).features;
  return features;
}

TEST(Trainer, ADivergedActionFliesNothingRatherThanTheRigsPid) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const Eigen::VectorXf diverged = after_held_action("off", nan, nan);
  EXPECT_EQ(diverged, after_held_action("off", 0.0f, 0.0f));  // engine off: free fall
  EXPECT_NE(diverged, after_held_action("off", 0.0f, 0.6f));
}

TEST(Trainer, TheTrainingEnvironmentFliesTheArbitersSideModulation) {
  // A side command inside the dead band does nothing unmodulated ...
  EXPECT_EQ(after_held_action("off", 0.3f), after_held_action("off", 0.0f));
  // ... and fires pulses modulated.
  EXPECT_NE(after_held_action("sigma-delta", 0.3f), after_held_action("sigma-delta", 0.0f));
  // The trainings differ, and so must their fingerprints (a checkpoint of
  // one is not resumed as the other).
  CampaignOptions o;
  o.out = "unused";
  TrainingJob job;
  job.setup = make_rig_setup(o);
  const std::uint64_t off = training_fingerprint(job);
  job.setup.arbiter.side_modulation = SideModulation::kSigmaDelta;
  EXPECT_NE(training_fingerprint(job), off);
}

/// Ten steps of reward 1, 2, ..., 10 whatever the action; records the actions.
class CountingEnv final : public TrainingEnvironment {
 public:
  Eigen::VectorXf reset(std::uint64_t, std::uint64_t) override {
    steps_ = 0;
    return Eigen::VectorXf::Zero(kPolicyStateSize);
  }
  EnvStep step(const Eigen::VectorXf& action) override {
    actions.push_back(action[0]);
    ++steps_;
    EnvStep s;
    s.features = Eigen::VectorXf::Constant(kPolicyStateSize, float(steps_));
    s.reward = steps_;
    s.done = s.terminal = steps_ == 10;
    return s;
  }
  Score score() const override { return {}; }
  std::vector<float> actions;

 private:
  int steps_ = 0;
};

/// Episodes of five steps that all land with the full fitness, each more
/// precisely than the one before (the error 1 / episodes begun).
class EverMorePreciseEnv final : public TrainingEnvironment {
 public:
  Eigen::VectorXf reset(std::uint64_t, std::uint64_t) override {
    steps_ = 0;
    ++episodes_;
    return Eigen::VectorXf::Zero(kPolicyStateSize);
  }
  EnvStep step(const Eigen::VectorXf&) override {
    EnvStep s;
    s.features = Eigen::VectorXf::Zero(kPolicyStateSize);
    s.done = s.terminal = ++steps_ == 5;
    return s;
  }
  Score score() const override { return {5.0, true, "landed", 1.0 / episodes_}; }

 private:
  int steps_ = 0;
  int episodes_ = 0;
};

TEST(Trainer, KeepPreciseKeepsTheMostPreciseOfTheValidationsTiedOnFitness) {
  // Every validation (after episodes 3 and 6) has the full fitness: the
  // default keeps the first, --keep precise the later, more precise one.
  const auto dir = testing::temp_dir("train-keep");
  TrainingJob job = tiny_job(dir / "a");
  EverMorePreciseEnv first_env;
  EXPECT_EQ(train(job, first_env).best_episode, 3u);
  const std::uint64_t by_fitness = training_fingerprint(job);
  job.settings.keep = TrainerSettings::Keep::kPrecise;
  EXPECT_NE(training_fingerprint(job), by_fitness);
  job.dir = dir / "b";
  EverMorePreciseEnv precise_env;
  const TrainingOutcome precise = train(job, precise_env);
  EXPECT_EQ(precise.best_episode, 6u);
  EXPECT_EQ(precise.best_validation_fitness, 5.0);
  // validation.csv says which validation's policy each run kept.
  const auto kept_column = [](const std::filesystem::path& csv) {
    std::ifstream in(csv);
    std::string line, kept;
    std::getline(in, line);
    EXPECT_EQ(line, "episode,mean_fitness,landed,precision_error,kept");
    while (std::getline(in, line))
      kept += line.back();
    return kept;
  };
  EXPECT_EQ(kept_column(dir / "a" / "validation.csv"), "10");
  EXPECT_EQ(kept_column(dir / "b" / "validation.csv"), "11");
  std::filesystem::remove_all(dir);
}

/// One episode of `env` from its reset, flying the actions 1, 2, 3, ...:
/// each decision's summed reward; `last` is the final step.
std::vector<double> rewards_of_an_episode(ActionRepeat& env, EnvStep& last) {
  env.reset(0, 0);
  Eigen::VectorXf action = Eigen::VectorXf::Zero(kPolicyActionSize);
  std::vector<double> rewards;
  last = EnvStep{};
  for (float a = 1.0f; !last.done; a += 1.0f) {
    action[0] = a;
    last = env.step(action);
    rewards.push_back(last.reward);
  }
  return rewards;
}

TEST(ActionRepeat, FliesEachActionForItsStepsAndSumsTheirRewards) {
  CountingEnv inner;
  ActionRepeat env(inner, ActionSchedule{4});
  EnvStep s;
  EXPECT_EQ(rewards_of_an_episode(env, s),
            (std::vector<double>{1 + 2 + 3 + 4, 5 + 6 + 7 + 8, 9 + 10}));
  EXPECT_EQ(inner.actions, (std::vector<float>{1, 1, 1, 1, 2, 2, 2, 2, 3, 3}));
  EXPECT_TRUE(s.terminal);
  EXPECT_EQ(s.features[0], 10.0f);  // the last step's
}

TEST(ActionRepeat, AShorterFirstHoldDecidesAgainAfterItAndAfterEveryReset) {
  CountingEnv inner;
  ActionRepeat env(inner, ActionSchedule{4, 1});
  for (int episode = 0; episode < 2; ++episode) {
    inner.actions.clear();
    EnvStep s;
    EXPECT_EQ(rewards_of_an_episode(env, s),
              (std::vector<double>{1, 2 + 3 + 4 + 5, 6 + 7 + 8 + 9, 10}));
    EXPECT_EQ(inner.actions, (std::vector<float>{1, 2, 2, 2, 2, 3, 3, 3, 3, 4}));
  }
}

TEST(Trainer, TheTrainingEnvironmentFliesFeBelowZeroAsTheEnginesPulsesWhenAskedTo) {
  constexpr int kVy = 3;  // the features' vertical speed
  // Without the pulses fe <= 0 is the engine off: -0.5 falls as freely as -1.
  EXPECT_EQ(after_held_action("off", 0.0f, -0.5f), after_held_action("off", 0.0f, -1.0f));
  // With them -1 is still off, 0 the minimum throttle, and -0.5 half the
  // minimum on average: slower than a free fall, faster than the minimum.
  EXPECT_EQ(after_held_action("off", 0.0f, -1.0f, true), after_held_action("off", 0.0f, -1.0f));
  const float free_fall = after_held_action("off", 0.0f, -1.0f)[kVy];
  const float pulsed = after_held_action("off", 0.0f, -0.5f, true)[kVy];
  const float minimum = after_held_action("off", 0.0f, 0.0f, true)[kVy];
  EXPECT_GT(pulsed, free_fall);
  EXPECT_LT(pulsed, minimum);
}

TEST(Trainer, APolicyTrainedWithAnActionRepeatRecordsIt) {
  const auto dir = testing::temp_dir("train-repeat");
  TrainingJob job = tiny_job(dir / "a");
  const std::uint64_t every_step = training_fingerprint(job);
  job.settings.action_repeat = 4;
  EXPECT_NE(training_fingerprint(job), every_step);
  train(job);
  EXPECT_EQ(load_policy(dir / "a" / "policy.json").action_repeat, 4);
  job.settings.engine_pulses = true;
  EXPECT_NE(training_fingerprint(job), every_step);
  job.dir = dir / "b";
  train(job);
  EXPECT_TRUE(load_policy(dir / "b" / "policy.json").engine_pulses);
  const std::uint64_t pulses = training_fingerprint(job);
  job.settings.first_hold = 1;
  EXPECT_NE(training_fingerprint(job), pulses);
  job.dir = dir / "c";
  train(job);
  EXPECT_EQ(load_policy(dir / "c" / "policy.json").first_hold, 1);
  job.settings.first_hold = 5;
  EXPECT_THROW(validate_settings(job.settings), InputError);
  job.settings.first_hold = 0;
  job.settings.action_repeat = 61;
  EXPECT_THROW(validate_settings(job.settings), InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace hydestoc
