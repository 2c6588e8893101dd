// hydestoc-mc: a Monte Carlo campaign on the local rig.
//   hydestoc-mc --rule pid --scenario reference --episodes 100 --seed 1 --out DIR [--jobs 2]

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cstdio>

#include "components/campaign/campaign.h"
#include "sim/base/tool_main.h"

int main(int argc, char** argv) {
  CLI::App app(
      "Runs a Monte Carlo campaign of landings on the local rig and writes its run folder.",
      "hydestoc-mc");
  hydestoc::CampaignOptions options;
  hydestoc::add_campaign_options(app, options);
  hydestoc::add_jobs_option(app, options);
  return hydestoc::run_tool(app, argc, argv, [&] {
    options.command = hydestoc::recorded_command("hydestoc-mc", argc, argv);
    const hydestoc::Summary summary = hydestoc::run_local_campaign(options).summary;
    fmt::print("{} on {} ({} episodes from seed {}):\n{}", options.rule, options.scenario,
               options.episodes, options.seed, hydestoc::summary_table(summary));
    spdlog::info("wrote {}", options.out.string());
    return 0;
  });
}
