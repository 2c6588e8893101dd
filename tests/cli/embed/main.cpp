// Flies episodes 0..N-1 of a PID campaign on the embedded local rig and
// prints each one's outcome and miss as episodes.csv writes them.
//   embed SEED N

#include <fmt/format.h>

#include <cstdlib>
#include <string>

#include "components/campaign/campaign.h"
#include "components/rig/local_rig.h"

int main(int argc, char** argv) {
  if (argc != 3)
    return 2;
  hydestoc::CampaignOptions options;
  options.out = "unused";
  const std::string config = EMBED_CONFIG_DIR;
  options.vehicle_file = config + "/vehicle.yaml";
  options.scenarios_file = config + "/scenarios.yaml";
  options.gains_file = config + "/pid_gains.yaml";
  hydestoc::LocalRig rig(hydestoc::make_rig_setup(options));
  const std::uint64_t seed = std::strtoull(argv[1], nullptr, 10);
  for (std::uint64_t i = 0; i < std::strtoull(argv[2], nullptr, 10); ++i) {
    const hydestoc::EpisodeRecord r = rig.run_episode(seed, i);
    fmt::print("{},{}\n", hydestoc::outcome_name(r.result.outcome), r.result.miss_m);
  }
  return 0;
}
