// The PbGA search: the tiny preset runs the whole machinery (mapping,
// replication, selection, crossover, mutation, elitism) and writes its
// files, and the number of threads does not change a bit of the result.

#include "tuning/ga/ga.h"

#include <fmt/format.h>

#include <gtest/gtest.h>

#include <algorithm>

#include "components/campaign/campaign.h"
#include "components/ddpg/policy.h"
#include "sim/base/input_error.h"
#include "sim/base/staged_dir.h"
#include "tests/test_support.h"

namespace hydestoc {
namespace {

GaJob tiny_job(const std::filesystem::path& dir, int jobs) {
  GaJob job;
  CampaignOptions o;
  o.out = "unused";
  job.setup = make_rig_setup(o);
  job.settings = ga_preset("tiny");
  job.settings.seed = 3;
  job.dir = dir;
  job.jobs = jobs;
  return job;
}

TEST(Ga, TinyPresetRunsEveryPhaseAndWritesItsFiles) {
  const auto dir = testing::temp_dir("ga");
  const GaResult r = run_ga(tiny_job(dir / "search", 1));
  // 4 in generation 0, then 3 offspring beside the 1 elite.
  ASSERT_EQ(r.individuals.size(), 7u);
  EXPECT_EQ(r.individuals[0].phase, "replication");
  EXPECT_EQ(r.individuals[1].phase, "mapping");
  for (const Individual& i : r.individuals) {
    EXPECT_GE(i.fitness_mean, 0.0);
    EXPECT_LE(i.fitness_mean, 5.0);
    EXPECT_EQ(i.training_seeds.size(), 1u);
    if (i.generation == 1) {
      EXPECT_GE(i.parents.size(), 2u);
      for (int p : i.parents)
        EXPECT_LT(p, 4);  // parents come from generation 0
    }
  }
  for (const char* f : {"individuals.csv", "best_rsf.yaml", "best_policy.json",
                        "generation_best/generation-0.yaml", "generation_best/generation-1.yaml"})
    EXPECT_TRUE(std::filesystem::exists(dir / "search" / f)) << f;
  // The best RSF file is a valid individual with the best one's genes.
  const RewardShaping best = load_reward_shaping(dir / "search" / "best_rsf.yaml");
  EXPECT_EQ(best.weights, r.individuals[std::size_t(r.best)].rsf.weights);
  std::filesystem::remove_all(dir);
}

TEST(Ga, OneAndTwoJobsGiveTheSameSearch) {
  const auto dir = testing::temp_dir("ga-jobs");
  run_ga(tiny_job(dir / "one", 1));
  run_ga(tiny_job(dir / "two", 2));
  EXPECT_EQ(read_file(dir / "one" / "individuals.csv"), read_file(dir / "two" / "individuals.csv"));
  EXPECT_EQ(read_file(dir / "one" / "best_policy.json"),
            read_file(dir / "two" / "best_policy.json"));
  std::filesystem::remove_all(dir);
}

bool on_ladder(std::size_t gene, double value) {
  const auto& l = kHyperLadders[gene];
  return std::find(l.begin(), l.end(), value) != l.end();
}

TEST(Ga, SearchesTheHyperparametersOnlyWhenAsked) {
  const auto dir = testing::temp_dir("ga-hyper");
  GaJob job = tiny_job(dir / "rsf-only", 1);
  job.settings.population = 18;  // the replication, 16 mapping candidates, a random one
  job.settings.generations = 1;
  const Hyperparameters own{job.settings.training.agent.actor_learning_rate,
                            job.settings.training.agent.critic_learning_rate,
                            job.settings.training.agent.gamma, job.settings.training.agent.batch};
  const auto same = [](const Hyperparameters& a, const Hyperparameters& b) {
    return a.actor_lr == b.actor_lr && a.critic_lr == b.critic_lr && a.gamma == b.gamma &&
           a.batch == b.batch;
  };
  for (const Individual& i : run_ga(job).individuals)
    EXPECT_TRUE(same(i.hyper, own)) << i.id;

  job.dir = dir / "with-hyper";
  job.settings.search_hyperparameters = true;
  const GaResult r = run_ga(job);
  for (const Individual& i : r.individuals) {
    if (i.phase == "random") {
      EXPECT_TRUE(on_ladder(0, i.hyper.actor_lr) && on_ladder(1, i.hyper.critic_lr) &&
                  on_ladder(2, i.hyper.gamma) && on_ladder(3, i.hyper.batch))
          << i.id;
      // Its training flew them.
      const std::string policy =
          read_file(dir / "with-hyper" / "trainings" /
                    fmt::format("individual-{}-training-0", i.id) / "policy.json");
      EXPECT_NE(policy.find(fmt::format("critic lr {}, gamma {}, batch {})", i.hyper.critic_lr,
                                        i.hyper.gamma, i.hyper.batch)),
                std::string::npos)
          << policy.substr(0, 600);
    } else {
      EXPECT_TRUE(same(i.hyper, own)) << i.id << " " << i.phase;
    }
  }
  // The table per phase and the mapping candidates' actuator usage.
  const std::string phases = read_file(dir / "with-hyper" / "phases.csv");
  EXPECT_NE(phases.find("\nmapping,16,"), std::string::npos) << phases;
  EXPECT_NE(phases.find("\nreplication,1,"), std::string::npos) << phases;
  const std::string mapping = read_file(dir / "with-hyper" / "mapping.csv");
  EXPECT_EQ(std::count(mapping.begin(), mapping.end(), '\n'), 17) << mapping;
  EXPECT_NE(mapping.find(",theta,on,"), std::string::npos) << mapping;
  std::filesystem::remove_all(dir);
}

TEST(Ga, TrainsWithTheActionRepeatItIsGiven) {
  // (Its fingerprint holds the training's, which names the repeat: Trainer tests.)
  const auto dir = testing::temp_dir("ga-repeat");
  GaJob job = tiny_job(dir / "search", 2);
  job.settings.training.action_repeat = 4;
  job.settings.training.n_step = 3;
  run_ga(job);
  EXPECT_EQ(load_policy(dir / "search" / "best_policy.json").action_repeat, 4);
  std::filesystem::remove_all(dir);
}

TEST(Ga, HyperparameterMutationsStepAlongTheLadders) {
  const auto dir = testing::temp_dir("ga-hyper-step");
  GaJob job = tiny_job(dir / "search", 2);
  job.settings.search_hyperparameters = true;
  job.settings.mutation_probability = 1.0;
  job.settings.population = 8;
  job.settings.generations = 6;
  // 35 offspring, each mutated by one of 6 operators: none is a hyper-step
  // with probability (5/6)^35 = 0.002 (the draws are our own seeded stream).
  const GaResult r = run_ga(job);
  int stepped = 0;
  for (const Individual& i : r.individuals) {
    stepped += i.phase.find("+hyper-step") != std::string::npos;
    EXPECT_TRUE(on_ladder(0, i.hyper.actor_lr) && on_ladder(1, i.hyper.critic_lr) &&
                on_ladder(2, i.hyper.gamma) && on_ladder(3, i.hyper.batch))
        << i.id;  // the small profile's own values are rungs too
  }
  EXPECT_GT(stepped, 0) << "no offspring was mutated by a hyper-parameter step";
  std::filesystem::remove_all(dir);
}

TEST(Ga, RefusesBadPresetsAndSizes) {
  EXPECT_THROW(ga_preset("huge"), InputError);
  GaJob job = tiny_job(testing::temp_dir("ga-bad") / "search", 1);
  job.settings.elite = job.settings.population;
  EXPECT_THROW(run_ga(job), InputError);
  EXPECT_FALSE(std::filesystem::exists(job.dir));
}

}  // namespace
}  // namespace hydestoc
