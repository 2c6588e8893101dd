// hydestoc-hswitch: the switching-altitude study of HYDESTOC on the local
// rig: campaigns over h_switch values and TVC settings on the same seeds,
// the tables, the ANOVA with its checks, and the optimum.
//   hydestoc-hswitch --policy FILE --h-switch-m 1,2,5,8,10,15 --tvc on,off
//                    --scenario reference --episodes 100 --seed 1 --out DIR

#include <fmt/format.h>

#include "sim/base/input_error.h"
#include "sim/base/tool_main.h"
#include "tuning/study/switching_study.h"

using namespace hydestoc;  // NOLINT: a tool's main

int main(int argc, char** argv) {
  CLI::App app("The switching-altitude study of HYDESTOC on the local rig.", "hydestoc-hswitch");
  SwitchingStudyOptions o;
  o.h_switch_m = {1, 2, 5, 8, 10, 15};
  o.tvc = {"on", "off"};
  CampaignOptions& c = o.campaign;
  CLI::Option* heights =
      add_list_option(app, "--h-switch-m", o.h_switch_m, "switching altitudes, m")
          ->capture_default_str();
  // The flag's old spelling, still read (campaign_options.h).
  app.add_option("--h-switch", o.h_switch_m)->delimiter(',')->group("")->excludes(heights);
  add_list_option(app, "--tvc", o.tvc, "TVC settings")->capture_default_str();
  app.add_option("--scenario", c.scenario, "scenario set")->capture_default_str();
  app.add_option("--episodes", c.episodes, "episodes per configuration")->capture_default_str();
  app.add_option("--seed", c.seed, "campaign seed (the same for every configuration)")
      ->capture_default_str();
  app.add_option("--wind", c.wind, "replace the set's wind");
  app.add_option("--policy", c.settings_files[kDdpgSource], "the DDPG policy")->required();
  add_arbiter_options(app, c);
  add_jobs_option(app, c);
  app.add_option("--gains", c.gains_file, "PID gains (default: the shipped ones)");
  app.add_option("--vehicle", c.vehicle_file, "vehicle file (default: the shipped one)");
  app.add_option("--scenarios", c.scenarios_file, "scenarios file (default: the shipped one)");
  app.add_option("--out", c.out, "study folder to write")->required();
  app.add_flag("--replace", c.replace, "replace the study folder if it exists");
  return run_tool(app, argc, argv, [&] {
    if (c.episodes == 0)
      throw InputError("--episodes: expected at least 1");
    // Refuse bad files and names before the first campaign.
    c.rule = "hydestoc";
    make_rig_setup(c);
    const SwitchingStudy study = run_switching_study(o);
    fmt::print("{}study: {}\n", switching_study_text(study), c.out.string());
    return 0;
  });
}
