// The PbGA search: the tiny preset runs the whole machinery (mapping,
// replication, selection, crossover, mutation, elitism) and writes its
// files, and the number of threads does not change a bit of the result.

#include "tuning/ga.h"

#include <gtest/gtest.h>

#include "components/rig/campaign.h"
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

TEST(Ga, RefusesBadPresetsAndSizes) {
  EXPECT_THROW(ga_preset("huge"), InputError);
  GaJob job = tiny_job(testing::temp_dir("ga-bad") / "search", 1);
  job.settings.elite = job.settings.population;
  EXPECT_THROW(run_ga(job), InputError);
  EXPECT_FALSE(std::filesystem::exists(job.dir));
}

}  // namespace
}  // namespace hydestoc
