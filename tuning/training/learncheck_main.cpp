// hydestoc-learncheck: the trainer's pass rate on the point mass over seeds.
//   hydestoc-learncheck --seeds 40 --first-seed 1 --jobs 2 [--csv FILE] [--episodes N]
//                       [the trainer overrides: --gamma G --tau T --actor-lr A ...]
// Each seed trains the point-mass settings (tuning/training/learning_check.h) and
// passes if its best validation reaches the bar. `--tau 1` makes the target
// networks copies of the online ones (no target network); `--gamma 0` a
// critic that sees only the next reward: both are broken agents the check
// must tell from a healthy one.

#include <fmt/format.h>
#include <unistd.h>

#include <optional>

#include "sim/base/input_error.h"
#include "sim/base/staged_dir.h"
#include "sim/base/tool_main.h"
#include "tuning/training/learning_check.h"
#include "tuning/training/trainer_options.h"

using namespace hydestoc;  // NOLINT: a tool's main

int main(int argc, char** argv) {
  CLI::App app("Measures the DDPG trainer's per-seed pass rate on the point-mass task.",
               "hydestoc-learncheck");
  int seeds = 20, jobs = 2;
  std::uint64_t first_seed = 1;
  LearningBar bar;
  TrainerOverrides overrides;
  std::optional<std::uint64_t> episodes;
  std::filesystem::path csv, keep_runs;
  app.add_option("--seeds", seeds, "how many seeds to train")->capture_default_str();
  app.add_option("--first-seed", first_seed, "the first training seed")->capture_default_str();
  app.add_option("--jobs", jobs, "seeds trained at a time (threads)")->capture_default_str();
  app.add_option("--need-landed", bar.landed, "bar: validation episodes at rest")
      ->capture_default_str();
  app.add_option("--need-fitness", bar.fitness, "bar: mean validation fitness")
      ->capture_default_str();
  add_trainer_overrides(app, overrides);  // defaults: point_mass_settings()
  app.add_option("--episodes", episodes, "training episodes per seed (default: the check's)");
  app.add_option("--csv", csv, "write seed,landed,fitness,best_episode,passed here");
  app.add_option("--keep-runs", keep_runs,
                 "keep each seed's run folder (seed-N: curves, policy) under this folder");
  return run_tool(app, argc, argv, [&] {
    TrainerSettings s = point_mass_settings();
    apply_trainer_overrides(overrides, s);
    s.episodes = episodes.value_or(s.episodes);
    const bool keep = !keep_runs.empty();
    const std::filesystem::path work = keep ? keep_runs
                                            : std::filesystem::temp_directory_path() /
                                                  fmt::format("hydestoc-learncheck-{}", ::getpid());
    const std::vector<SeedResult> results =
        check_point_mass_learning(s, first_seed, seeds, jobs, work, bar, keep);
    if (!keep)
      std::filesystem::remove_all(work);
    std::string table = "seed,landed,fitness,best_episode,passed\n";
    int passed = 0;
    for (const SeedResult& r : results) {
      table +=
          fmt::format("{},{},{:.4f},{},{}\n", r.seed, r.outcome.best_validation_landed,
                      r.outcome.best_validation_fitness, r.outcome.best_episode, r.passed ? 1 : 0);
      passed += r.passed ? 1 : 0;
    }
    if (!csv.empty())
      write_file_atomically(csv, table);
    fmt::print("{}{} of {} seeds passed ({:.3f}); bar: >= {} of {} at rest, fitness >= {}\n", table,
               passed, seeds, double(passed) / seeds, bar.landed, s.validation_episodes,
               bar.fitness);
    return 0;
  });
}
