#include "tuning/training/learning_check.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <mutex>

#include "components/campaign/progress.h"
#include "sim/base/input_error.h"
#include "sim/base/parallel_for.h"
#include "tuning/training/point_mass_env.h"

namespace hydestoc {

TrainerSettings point_mass_settings() {
  TrainerSettings s = trainer_profile("small");
  s.agent.actor_hidden = {32, 32};
  s.agent.critic_hidden = {32, 32};
  s.agent.tau = 0.01;
  s.episodes = 400;
  s.max_steps = 100;
  s.standardisation_episodes = 5;
  s.validate_every = 20;
  s.validation_episodes = 20;
  return s;
}

std::vector<SeedResult> check_point_mass_learning(const TrainerSettings& s,
                                                  std::uint64_t first_seed, int seeds, int jobs,
                                                  const std::filesystem::path& dir,
                                                  const LearningBar& bar, bool keep_runs) {
  if (seeds < 1)
    throw InputError(fmt::format("--seeds: expected at least 1, got {}", seeds));
  if (jobs < 1)
    throw InputError(fmt::format("--jobs: expected at least 1, got {}", jobs));
  validate_settings(s);
  std::vector<SeedResult> results(static_cast<std::size_t>(seeds));
  std::mutex lock;  // guards what follows
  int done = 0, passed = 0;
  Progress progress("learning-check seeds", static_cast<std::uint64_t>(seeds));

  const auto train_seed = [&](int i) {
    TrainingJob job;
    job.settings = s;
    job.settings.seed = first_seed + static_cast<std::uint64_t>(i);
    job.trained_by = "learning check";
    job.dir = dir / fmt::format("seed-{}", job.settings.seed);
    PointMassEnv env;
    SeedResult& r = results[static_cast<std::size_t>(i)];
    r.seed = job.settings.seed;
    r.outcome = train(job, env);
    r.passed = r.outcome.best_validation_landed >= bar.landed &&
               r.outcome.best_validation_fitness >= bar.fitness;
    if (!keep_runs)
      std::filesystem::remove_all(job.dir);
    const std::lock_guard guard(lock);
    ++done;
    passed += r.passed ? 1 : 0;
    spdlog::info("seed {}: best validation {}/{} at rest, fitness {:.3f}: {}", r.seed,
                 r.outcome.best_validation_landed, s.validation_episodes,
                 r.outcome.best_validation_fitness, r.passed ? "passes" : "fails");
    progress.update(static_cast<std::uint64_t>(done), fmt::format("{} of {} passed", passed, done));
  };
  parallel_for(static_cast<std::size_t>(seeds), jobs,
               [&](int, std::size_t i) { train_seed(static_cast<int>(i)); });
  return results;
}

}  // namespace hydestoc
