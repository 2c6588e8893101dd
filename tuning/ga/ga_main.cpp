// hydestoc-ga: the PbGA reward-shaping search on the local rig.
//   hydestoc-ga --preset tiny|small|paper --seed 1 --jobs 2 --out DIR [--resume]
//               [--search-hyperparameters true|false] [the trainer's overrides:
//               --action-repeat K, --n-step N, --tau T, ... (trainer_options.h)]
//   mpirun -np N hydestoc-ga ... (built with MPI): the evaluations farmed to
//               N ranks (ga_farm.h), the same search as --jobs.

#include <fmt/format.h>

#include "components/campaign/campaign.h"
#include "sim/base/input_error.h"
#include "sim/base/tool_main.h"
#include "tuning/ga/ga.h"
#include "tuning/training/trainer_options.h"
#ifdef HYDESTOC_WITH_MPI
#include "components/campaign/mpi_farm.h"
#include "tuning/ga/ga_farm.h"
#endif

using namespace hydestoc;  // NOLINT: a tool's main

int main(int argc, char** argv) {
#ifdef HYDESTOC_WITH_MPI
  const MpiFarm mpi(&argc, &argv);
#endif
  CLI::App app("The PbGA reward-shaping search over DDPG trainings on the local rig.",
               "hydestoc-ga");
  std::string preset = "small";
  CampaignOptions campaign;
  GaJob job;
  std::uint64_t seed = 1;
  std::optional<int> population, generations, trainings, test_landings;
  std::optional<std::uint64_t> episodes;
  app.add_option("--preset", preset, "tiny, small or paper")->capture_default_str();
  app.add_option("--seed", seed, "the search's seed")->capture_default_str();
  app.add_option("--jobs", job.jobs, "individuals evaluated at once (same result for any)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  app.add_option("--population", population, "individuals per generation (default: preset's)");
  app.add_option("--generations", generations, "generations (default: the preset's)");
  app.add_option("--trainings", trainings, "trainings per individual (default: the preset's)");
  app.add_option("--test-landings", test_landings,
                 "test landings per training (default: preset's)");
  app.add_option("--episodes", episodes, "episodes per training (default: the preset's)");
  TrainerOverrides overrides;  // every training's, over the preset's profile
  add_trainer_overrides(app, overrides);
  app.add_option("--scenario", campaign.scenario, "scenario set")->capture_default_str();
  app.add_option("--vehicle", campaign.vehicle_file, "vehicle file (default: the shipped one)");
  app.add_option("--scenarios", campaign.scenarios_file, "scenarios file (default: shipped)");
  app.add_option("--out", campaign.out, "search folder to write (staged as OUT.partial)")
      ->required();
  std::optional<bool> hyper;
  app.add_option("--search-hyperparameters", hyper,
                 "also search the actor and critic learning rates, the discount and the batch "
                 "size (true/false; default: the preset's)");
  app.add_flag("--resume", job.resume, "go on from OUT.partial after a kill");
  const int status = run_tool(app, argc, argv, [&] {
    GaSettings& s = job.settings;
    s = ga_preset(preset);
    s.seed = seed;
    s.population = population.value_or(s.population);
    s.generations = generations.value_or(s.generations);
    s.trainings = trainings.value_or(s.trainings);
    s.test_landings = test_landings.value_or(s.test_landings);
    s.training.episodes = episodes.value_or(s.training.episodes);
    apply_trainer_overrides(overrides, s.training);
    s.search_hyperparameters = hyper.value_or(s.search_hyperparameters);
    job.setup = make_rig_setup(campaign);
    job.config_digest = config_digest(campaign.vehicle_file, campaign.scenarios_file, {});
    job.dir = campaign.out;
#ifdef HYDESTOC_WITH_MPI
    if (mpi.size() > 1) {
      if (job.jobs > 1)
        throw InputError(
            "--jobs: not with mpirun (each rank evaluates one individual at a time; "
            "give mpirun -np the number of evaluations at once)");
      if (mpi.rank() > 0) {
        serve_evaluations(mpi, job);
        return 0;
      }
      job.farm = [&mpi](const GaJob& j, const std::filesystem::path& work,
                        const std::vector<const Individual*>& todo,
                        const auto& done) { farm_evaluations(mpi, j, work, todo, done); };
    }
#endif
    const GaResult r = run_ga(job);
#ifdef HYDESTOC_WITH_MPI
    mpi.stop_workers();
#endif
    const Individual& best = r.individuals[std::size_t(r.best)];
    fmt::print("{} individuals; best #{} (generation {}, {}): fitness {:.3f} +- {:.3f}\n{}",
               r.individuals.size(), best.id, best.generation, best.phase, best.fitness_mean,
               best.fitness_std, rsf_yaml(best.rsf));
    return 0;
  });
#ifdef HYDESTOC_WITH_MPI
  if (status != 0 && mpi.size() > 1)
    mpi.abort(status);  // the other ranks would wait for this one for ever
#endif
  return status;
}
