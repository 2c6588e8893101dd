// hydestoc-bench-mpc: the MPC's solve time per step, one core (a benchmark,
// not a test). Flies reference episodes with the MPC on the local rig,
// records what it measured, then replays those measurements through a fresh
// MPC with a clock around each command: the same solves (the MPC depends on
// its measurements alone), timed without the rest of the rig.
//   hydestoc-bench-mpc [--episodes 20] [--seed 9101] [--mpc FILE]

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "components/campaign/campaign.h"
#include "components/mpc/mpc_guidance.h"
#include "sim/base/tool_main.h"

int main(int argc, char** argv) {
  using namespace hydestoc;  // NOLINT: a tool's main
  CLI::App app("Times the MPC's solves, step by step, on reference episodes.",
               "hydestoc-bench-mpc");
  CampaignOptions o;
  o.rule = "mpc";
  o.side_modulation = "sigma-delta";
  o.episodes = 20;
  o.seed = 9101;
  o.out = "unused";
  app.add_option("--episodes", o.episodes, "reference episodes")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  app.add_option("--seed", o.seed, "their base seed")->capture_default_str();
  std::filesystem::path mpc_file;
  app.add_option("--mpc", mpc_file, "MPC settings file (default: the shipped mpc.yaml)");
  return run_tool(app, argc, argv, [&] {
    o.settings_files["mpc"] = mpc_file;
    const RigSetup setup = make_rig_setup(o);
    LocalRig rig(setup);
    MpcGuidance mpc(load_mpc_config(or_shipped(mpc_file, "mpc.yaml")), setup.vehicle);
    std::vector<double> us;
    std::int64_t iterations = 0, invalid = 0, retried = 0;
    for (std::uint64_t i = 0; i < o.episodes; ++i) {
      std::vector<Measurement> measured;
      rig.run_episode(o.seed, i, [&](const StepRecord& r) { measured.push_back(r.measurement); });
      mpc.reset();
      for (const Measurement& m : measured) {
        if (m.foot_contact[0] || m.foot_contact[1])
          continue;  // no solve: every command is zero
        const auto start = std::chrono::steady_clock::now();
        const bool usable = mpc.command(m).has_value();
        us.push_back(
            std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
                .count());
        iterations += mpc.last_solve().iterations;
        retried += mpc.last_solve().retried ? 1 : 0;
        invalid += usable ? 0 : 1;
      }
    }
    std::sort(us.begin(), us.end());
    const auto quantile = [&](double q) {
      return us[std::min(us.size() - 1,
                         static_cast<std::size_t>(q * static_cast<double>(us.size())))];
    };
    const double n = static_cast<double>(us.size());
    fmt::print(
        "mpc: {} solves over {} reference episodes (seed {}): per step p50 {:.0f} us, p90 {:.0f} "
        "us, p99 {:.0f} us, max {:.0f} us; {:.1f} iterations per solve; {:.2f} % solved again "
        "from the cold guess; {:.2f} % without a usable plan\n",
        us.size(), o.episodes, o.seed, quantile(0.5), quantile(0.9), quantile(0.99), us.back(),
        static_cast<double>(iterations) / n, 100.0 * static_cast<double>(retried) / n,
        100.0 * static_cast<double>(invalid) / n);
    return 0;
  });
}
