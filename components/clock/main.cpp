// hydestoc-clock: the lockstep clock and campaign runner of the DDS rig.
//   hydestoc-clock --rig 3 --rule pid --scenario reference --episodes 20 --seed 3 --out DIR
//   hydestoc-clock --rig 3 --campaign FILE --out DIR
// Same campaign flags and the same files as the local rig's hydestoc-mc.

#include <spdlog/spdlog.h>

#include "components/bus/node_runtime.h"
#include "components/bus/real_time.h"
#include "components/clock/campaign_file.h"
#include "components/clock/lockstep_clock.h"
#include "lander.h"
#include "sim/base/duration_text.h"
#include "sim/base/input_error.h"
#include "sim/base/tool_main.h"

int main(int argc, char** argv) {
  CLI::App app("The lockstep clock: runs a Monte Carlo campaign over the DDS component set.",
               "hydestoc-clock");
  hydestoc::CampaignOptions options;
  hydestoc::add_campaign_options(app, options);
  // Not the clock's (refused below, pointing at the local rig): out of --help.
  app.get_option("--trajectories")->group("");
  std::uint32_t rig = 0;
  std::string campaign_file;
  double startup_s = 20.0, deadline_s = 5.0, rejoin_s = 3.0, realtime = 0.0;
  int steps_per_tick = hydestoc::ClockTiming{}.steps_per_tick;
  std::string budget;
  bool step_timing_rows = false;
  hydestoc::bus::RealTimeOptions real_time;
  hydestoc::bus::add_real_time_options(app, real_time, hydestoc::bus::kClockPriority);
  app.add_option("--rig", rig, "rig id (its own DDS domain), 0..230")
      ->check(CLI::Range(0, 230))
      ->capture_default_str();
  app.add_option("--campaign", campaign_file,
                 "campaign YAML (rule, scenario, episodes, seed, ...); flags given too win");
  app.add_option("--startup-timeout", startup_s, "seconds to wait for the members at the start")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--step-deadline", deadline_s,
                 "seconds a member may take for one step before it is taken for lost")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--rejoin-timeout", rejoin_s,
                 "seconds to wait for a lost required member's replacement")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--realtime", realtime, "pace at this multiple of real time (0: flat out)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--steps-per-tick", steps_per_tick,
                 "steps one Tick is the go for (1 when paced by --realtime)")
      ->check(CLI::Range(1, hydestoc_msg_kMaxMoreSteps + 1))
      ->capture_default_str();
  app.add_option("--budget", budget,
                 "paced: the time a step's chain may take from its release, e.g. 4ms or 500us "
                 "(default: the step's slot); later is an overrun (not --step-deadline's loss)");
  std::string overrun = "wait";
  app.add_option("--overrun", overrun,
                 "paced: what a step late past its budget does: wait (the plant waits; the local "
                 "rig's bytes) or hold (the arbiter flies without late guidance, recorded in "
                 "drops.csv; one host)")
      ->check(CLI::IsMember({"wait", "hold"}))
      ->capture_default_str();
  app.add_flag("--step-timing", step_timing_rows,
               "paced: also write each step's release jitter, completion latency and each "
               "member's execution time (step_timing.csv)");
  return hydestoc::run_tool(app, argc, argv, [&] {
    if (!options.trajectories.empty()) {
      throw hydestoc::InputError(
          "--trajectories: the clock writes none; record the rig (launch/montecarlo.sh --record "
          "BAG, or hydestoc-record) and write them with hydestoc-replay --bag BAG --trajectories "
          "DIR, or replay the episode on the local rig (hydestoc-mc), bit for bit");
    }
    if (!campaign_file.empty())
      hydestoc::apply_campaign_file(campaign_file, app, options);
    options.command = hydestoc::recorded_command("hydestoc-clock", argc, argv);
    auto ms = [](double s) {
      return std::chrono::milliseconds(static_cast<long long>(s * 1000.0));
    };
    hydestoc::ClockTiming timing{ms(startup_s), ms(deadline_s), ms(rejoin_s), realtime,
                                 steps_per_tick};
    if (!budget.empty())
      timing.budget = hydestoc::parse_duration_us(budget, "--budget");
    timing.step_timing_rows = step_timing_rows;
    if (overrun == "hold")
      timing.overrun = hydestoc::OverrunPolicy::kHold;
    // Before the participant: Cyclone's threads take the priorities --rt gives them.
    hydestoc::bus::enter_real_time(real_time);
    hydestoc::bus::NodeRuntime node(rig);
    hydestoc::LockstepClock clock(node, options, timing);
    return clock.run();
  });
}
