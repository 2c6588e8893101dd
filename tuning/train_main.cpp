// hydestoc-train: trains a DDPG policy on the local rig.
//   hydestoc-train --rsf config/rsf/reference.yaml --profile small --episodes 500 --seed 1 --out
//   DIR

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "components/ddpg/reward_shaping.h"
#include "components/rig/campaign.h"
#include "sim/base/input_error.h"
#include "sim/base/tool_main.h"
#include "tuning/trainer.h"

using namespace hydestoc;  // NOLINT: a tool's main

int main(int argc, char** argv) {
  CLI::App app("Trains a DDPG landing policy on the local rig.", "hydestoc-train");
  std::filesystem::path rsf_file = shipped_config_dir() / "rsf" / "reference.yaml";
  std::string profile = "small", tvc = "on";
  CampaignOptions campaign;
  TrainerSettings s;
  std::uint64_t episodes = 500, seed = 1, validate_every = 25;
  std::int64_t max_steps = 500;
  int validation_episodes = 10;
  app.add_option("--rsf", rsf_file, "reward-shaping individual")->capture_default_str();
  app.add_option("--profile", profile, "small or paper")->capture_default_str();
  app.add_option("--episodes", episodes, "training episodes")->capture_default_str();
  app.add_option("--seed", seed, "training seed")->capture_default_str();
  app.add_option("--scenario", campaign.scenario, "scenario set")->capture_default_str();
  app.add_option("--tvc", tvc, "thrust vector control: on or off")->capture_default_str();
  app.add_option("--max-steps", max_steps, "steps per training episode")->capture_default_str();
  app.add_option("--validate-every", validate_every, "episodes between validations")
      ->capture_default_str();
  app.add_option("--validation-episodes", validation_episodes, "episodes per validation")
      ->capture_default_str();
  app.add_option("--vehicle", campaign.vehicle_file, "vehicle file (default: the shipped one)");
  app.add_option("--scenarios", campaign.scenarios_file, "scenarios file (default: shipped)");
  app.add_option("--out", campaign.out, "run folder to write")->required();
  return run_tool(app, argc, argv, [&] {
    if (tvc != "on" && tvc != "off") {
      throw InputError(fmt::format("--tvc: expected on or off, got '{}'", tvc));
    }
    if (episodes == 0 || max_steps < 1 || validate_every == 0 || validation_episodes < 1) {
      throw InputError(
          "--episodes, --max-steps, --validate-every, --validation-episodes: "
          "expected at least 1");
    }
    s = trainer_profile(profile);
    s.episodes = episodes;
    s.seed = seed;
    s.max_steps = max_steps;
    s.validate_every = validate_every;
    s.validation_episodes = validation_episodes;
    s.tvc = tvc == "on";
    const RigSetup setup = make_rig_setup(campaign);
    const RewardShaping rsf = load_reward_shaping(rsf_file);
    std::string command = "hydestoc-train";
    for (int i = 1; i < argc; ++i)
      command += std::string(" ") + argv[i];
    const TrainingOutcome o = train(setup, rsf, s, campaign.out, command);
    fmt::print("best validation fitness {:.3f} after {} episodes; policy in {}/policy.json\n",
               o.best_validation_fitness, o.best_episode, campaign.out.string());
    return 0;
  });
}
