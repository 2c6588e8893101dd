#pragma once

// The per-step trajectories of the episodes a bag recorded, rebuilt from
// its stepped topics (the states, measurements, winds and actuator
// commands) into the local rig's trajectory CSV (trajectory_csv.h), so a
// DDS campaign's recording can be compared with the local rig's
// `--trajectories` files byte for byte.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "components/record/bag.h"

namespace hydestoc::record {

struct RecordedEpisode {
  std::uint32_t campaign = 0;
  std::uint32_t episode = 0;
  auto operator<=>(const RecordedEpisode&) const = default;
};

/// An episode's trajectory CSV, or why it cannot be rebuilt (a step or its
/// final state missing from the recording).
struct EpisodeTrajectory {
  std::string csv;
  std::string missing;  ///< empty when csv is whole
};

/// Every episode the bag holds samples of. Two samples of one topic and
/// step that differ are refused (InputError naming them).
std::map<RecordedEpisode, EpisodeTrajectory> bag_trajectories(BagReader& bag);

}  // namespace hydestoc::record
