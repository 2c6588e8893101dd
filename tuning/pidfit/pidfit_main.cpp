// hydestoc-pidfit: fits the PID gains with Ceres over a seeded training
// ensemble, then flies the starting and the fitted gains side by side on
// held-out campaigns (another base seed).
//   hydestoc-pidfit --ensemble reference:10,dispersed:10 --seed 1 --out DIR
//                   [--gains START.yaml] [--evaluate 100] [--eval-seed 1001]
//                   [--rule hydestoc --policy FILE --h-switch-m 8 ...]
// With --rule hydestoc the ensemble and the held-out campaigns fly
// HYDESTOC, so the PID is fitted on the states it takes over at.

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "components/campaign/campaign.h"
#include "sim/base/input_error.h"
#include "sim/base/staged_dir.h"
#include "sim/base/tool_main.h"
#include "tuning/pidfit/pid_fit.h"

using namespace hydestoc;  // NOLINT: a tool's main

namespace {

std::string side_by_side(const std::string& set, const Summary& before, const Summary& after) {
  const auto row = [](const char* label, const Summary& s) {
    return fmt::format("  {:<8} {:>6} {:>8} {:>10.3f} {:>12.3f} {:>9.3f} {:>8.3f}\n", label,
                       s.outcome_counts[0], s.episodes, s.miss_m.mean, s.td_speed_mps.mean,
                       s.fuel_kg.mean, s.mean_fitness);
  };
  return fmt::format("{} (held out):\n  {:<8} {:>6} {:>8} {:>10} {:>12} {:>9} {:>8}\n", set,
                     "gains", "landed", "of", "miss [m]", "|td_vy| [m/s]", "fuel [kg]", "fitness") +
         row("start", before) + row("fitted", after);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Fits the PID gains by nonlinear least squares (Ceres) on the local rig.",
               "hydestoc-pidfit");
  std::string ensemble = "reference:10,dispersed:10";
  std::vector<std::string> eval_sets{"reference", "dispersed"};
  PidFitOptions fit;
  CampaignOptions campaign;
  std::uint64_t evaluate = 100, eval_seed = 1001;
  app.add_option("--ensemble", ensemble, "training ensemble SET:EPISODES,...")
      ->capture_default_str();
  app.add_option("--seed", fit.seed, "the ensemble's seed")->capture_default_str();
  app.add_option("--max-iterations", fit.max_iterations, "Ceres iterations")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  app.add_option("--step", fit.step, "forward-difference step in u (gain = mid + half tanh u)")
      ->check(CLI::Range(1e-6, 0.5))
      ->capture_default_str();
  app.add_option("--initial-radius", fit.initial_radius, "Ceres' initial trust-region radius")
      ->check(CLI::Range(1e-6, 1e6))
      ->capture_default_str();
  std::vector<std::string> scales;
  app.add_option("--scale", scales,
                 "NAME=VALUE: one unit of a residual (lateral_rms 0.5 m, tilt_rms 0.05 rad, miss "
                 "0.1 m, td_vx 0.2 m/s, td_vy 0.5 m/s, td_tilt 0.035 rad, fuel 1 kg)");
  std::vector<std::string> bounds;
  app.add_option("--bound", bounds,
                 "GAIN=LO:HI: the fit's bounds of a gain instead of its defaults (e.g. "
                 "side_thrusters.x_coupling=0:16)");
  app.add_option("--jobs", fit.jobs, "threads over the ensemble (same result for any)")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  app.add_option("--evaluate", evaluate, "held-out episodes per set (0: none)")
      ->capture_default_str();
  add_list_option(app, "--eval-sets", eval_sets, "held-out scenario sets")->capture_default_str();
  app.add_option("--eval-seed", eval_seed, "held-out campaigns' seed")->capture_default_str();
  add_guidance_options(app, campaign);
  app.add_option("--gains", campaign.gains_file, "starting gains (default: the shipped ones)");
  app.add_option("--vehicle", campaign.vehicle_file, "vehicle file (default: the shipped one)");
  app.add_option("--scenarios", campaign.scenarios_file, "scenarios file (default: shipped)");
  app.add_option("--out", campaign.out, "run folder to write")->required();
  app.add_flag("--replace", campaign.replace, "replace the run folder if it exists");
  return run_tool(app, argc, argv, [&] {
    fit.ensemble = parse_ensemble(ensemble, "--ensemble");
    for (const std::string& scale : scales)
      set_residual_scale(fit.scales, scale, "--scale");
    for (const std::string& bound : bounds)
      set_gain_bound(fit, bound, "--bound");
    const std::vector<std::string> sets = evaluate > 0 ? eval_sets : std::vector<std::string>{};
    const RigSetup base = make_rig_setup(campaign);
    for (const std::string& set : sets)
      base.scenarios.set(set, "--eval-sets");  // refuses an unknown name before the long fit
    StagedDir out(campaign.out, campaign.replace);

    const PidFitResult r = fit_pid_gains(base, fit);
    const std::string command = recorded_command("hydestoc-pidfit", argc, argv);
    const std::filesystem::path gains_file = out.path() / "pid_gains.yaml";
    write_file_atomically(
        gains_file, pid_gains_yaml(r.gains, fmt::format("PID gains fitted by: {}\nCeres cost "
                                                        "{:.6g} -> {:.6g}",
                                                        command, r.initial_cost, r.final_cost)));
    std::string report = r.summary + fmt::format("\ncost before {:.6g}, after {:.6g}\n",
                                                 r.initial_cost, r.final_cost);
    fmt::print("{}", report);

    for (const std::string& set : sets) {
      CampaignOptions eval = campaign;
      eval.scenario = set;
      eval.episodes = evaluate;
      eval.seed = eval_seed;
      eval.replace = false;
      eval.out = out.path() / "eval" / (set + "-start");
      const Summary before = run_local_campaign(eval).summary;
      eval.gains_file = gains_file;
      eval.out = out.path() / "eval" / (set + "-fitted");
      const Summary after = run_local_campaign(eval).summary;
      const std::string table = side_by_side(set, before, after);
      fmt::print("{}", table);
      report += table;
    }
    write_file_atomically(out.path() / "report.txt", report);
    out.commit();
    fmt::print("fitted gains: {}\n", (campaign.out / "pid_gains.yaml").string());
    return 0;
  });
}
