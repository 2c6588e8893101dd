#pragma once

// One campaign flown in parts (hydestoc-mc or hydestoc-clock with
// --first-episode and --episodes: on several rigs, hosts or days) merged into
// the run folder that one run of all its episodes writes. episodes.csv,
// summary.json and summary.txt are the same bytes: the rows are the parts'
// lines in episode order and the summary is computed from the figures as the
// files hold them (results.h, RowFigures). campaign.json is the parts' own
// with the whole range and the merge's command.

#include <filesystem>
#include <string>
#include <vector>

namespace hydestoc {

struct MergeOptions {
  std::vector<std::filesystem::path> parts;  ///< run folders, in any order
  std::filesystem::path out;
  bool replace = false;
  std::string command;  ///< campaign.json's record of what made the whole
};

/// Refuses (InputError, naming the part and what differs) parts of other
/// configurations (campaign.json other than in its range and command), of
/// another file format, with a gap or an overlap between their episodes, or
/// whose rows are not the episodes their campaign.json says; nothing is
/// written then. Trajectory files are copied.
void merge_campaigns(const MergeOptions& options);

}  // namespace hydestoc
