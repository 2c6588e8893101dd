// hydestoc-crossval: trained policies x reward-shaping functions.
//   hydestoc-crossval --policies A.json,B.json --rsf R1.yaml,R2.yaml --landings 150 --out DIR

#include <fmt/format.h>

#include "components/campaign/campaign.h"
#include "sim/base/input_error.h"
#include "sim/base/tool_main.h"
#include "tuning/ga/crossval.h"

using namespace hydestoc;  // NOLINT: a tool's main

int main(int argc, char** argv) {
  CLI::App app("Cross-validates trained policies against reward-shaping functions.",
               "hydestoc-crossval");
  CrossvalOptions o;
  CampaignOptions campaign;
  std::string tvc = "on";
  add_list_option(app, "--policies", o.policies, "policy files")->required();
  add_list_option(app, "--rsf", o.rsfs, "reward-shaping files")->required();
  app.add_option("--landings", o.landings, "test landings per cell")->capture_default_str();
  app.add_option("--seed", o.seed, "the test landings' seed")->capture_default_str();
  app.add_option("--scenario", campaign.scenario, "scenario set")->capture_default_str();
  app.add_option("--tvc", tvc, "thrust vector control: on or off")->capture_default_str();
  app.add_option("--vehicle", campaign.vehicle_file, "vehicle file (default: the shipped one)");
  app.add_option("--scenarios", campaign.scenarios_file, "scenarios file (default: shipped)");
  app.add_option("--out", campaign.out, "folder to write")->required();
  app.add_flag("--replace", campaign.replace, "replace the folder if it exists");
  return run_tool(app, argc, argv, [&] {
    if (tvc != "on" && tvc != "off")
      throw InputError(fmt::format("--tvc: expected on or off, got '{}'", tvc));
    o.tvc = tvc == "on";
    const CrossvalResult r = run_crossval(make_rig_setup(campaign), o);
    write_crossval(r, campaign.out, campaign.replace);
    fmt::print("{}cross-validation: {}\n", crossval_text(r), campaign.out.string());
    return 0;
  });
}
