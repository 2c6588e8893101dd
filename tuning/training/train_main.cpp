// hydestoc-train: trains a DDPG policy on the local rig.
//   hydestoc-train --rsf config/rsf/reference.yaml --profile small --episodes 500 --seed 1
//                  --out DIR [--resume]

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "components/campaign/campaign.h"
#include "components/ddpg/reward_shaping.h"
#include "sim/base/input_error.h"
#include "sim/base/tool_main.h"
#include "tuning/training/trainer.h"
#include "tuning/training/trainer_options.h"

using namespace hydestoc;  // NOLINT: a tool's main

int main(int argc, char** argv) {
  CLI::App app("Trains a DDPG landing policy on the local rig.", "hydestoc-train");
  std::filesystem::path rsf_file;
  std::string profile = "small", tvc = "on";
  CampaignOptions campaign;
  const TrainerSettings defaults;
  std::uint64_t episodes = defaults.episodes, seed = defaults.seed,
                validate_every = defaults.validate_every;
  std::int64_t max_steps = defaults.max_steps;
  int validation_episodes = defaults.validation_episodes;
  bool resume = false;
  TrainerOverrides overrides;
  app.add_option("--rsf", rsf_file,
                 "reward-shaping individual (default: the shipped rsf/reference.yaml)");
  app.add_option("--profile", profile, "small or paper")->capture_default_str();
  app.add_option("--episodes", episodes, "training episodes")->capture_default_str();
  app.add_option("--seed", seed, "training seed")->capture_default_str();
  app.add_option("--scenario", campaign.scenario, "scenario set")->capture_default_str();
  app.add_option("--tvc", tvc, "thrust vector control: on or off")->capture_default_str();
  app.add_option("--side-modulation", campaign.side_modulation,
                 "side thrusters inside the dead band: off or sigma-delta")
      ->capture_default_str();
  app.add_option("--max-steps", max_steps, "control steps per training episode")
      ->capture_default_str();
  app.add_option("--validate-every", validate_every,
                 "episodes between validations (and checkpoints)")
      ->capture_default_str();
  app.add_option("--validation-episodes", validation_episodes, "episodes per validation")
      ->capture_default_str();
  add_trainer_overrides(app, overrides);
  std::string exploration = "ou";
  app.add_option("--exploration", exploration,
                 "ou (Ornstein-Uhlenbeck) or original (a' = 0.8 a + N(0, 0.4^2), the "
                 "rocket-lander agent's)")
      ->capture_default_str();
  app.add_option("--vehicle", campaign.vehicle_file, "vehicle file (default: the shipped one)");
  app.add_option("--scenarios", campaign.scenarios_file, "scenarios file (default: shipped)");
  app.add_option("--out", campaign.out, "run folder to write (staged as OUT.partial)")->required();
  app.add_flag("--resume", resume, "go on from OUT.partial's checkpoint after a kill");
  return run_tool(app, argc, argv, [&] {
    if (tvc != "on" && tvc != "off")
      throw InputError(fmt::format("--tvc: expected on or off, got '{}'", tvc));
    TrainingJob job;
    job.settings = trainer_profile(profile);
    TrainerSettings& s = job.settings;
    s.episodes = episodes;
    s.seed = seed;
    s.max_steps = max_steps;
    s.validate_every = validate_every;
    s.validation_episodes = validation_episodes;
    s.tvc = tvc == "on";
    apply_trainer_overrides(overrides, s);
    if (exploration == "original")
      s.exploration = TrainerSettings::Exploration::kShrink;
    else if (exploration != "ou")
      throw InputError(
          fmt::format("--exploration: expected ou or original, got '{}'", exploration));
    validate_settings(s);
    job.setup = make_rig_setup(campaign);
    job.rsf = load_reward_shaping(or_shipped(rsf_file, "rsf/reference.yaml"));
    job.config_digest = config_digest(campaign.vehicle_file, campaign.scenarios_file, {});
    job.dir = campaign.out;
    job.resume = resume;
    job.trained_by = recorded_command("hydestoc-train", argc, argv);
    const TrainingOutcome o = train(job);
    fmt::print("best validation fitness {:.3f} ({}/{} landed) after {} episodes; policy in {}\n",
               o.best_validation_fitness, o.best_validation_landed, s.validation_episodes,
               o.best_episode, (campaign.out / "policy.json").string());
    return 0;
  });
}
