#pragma once

// Two campaigns compared episode by episode: the same episode indices with
// the same episode seeds (so the same starts, winds and noise), each metric
// differenced where both landed. A pairing removes the spread that the
// episodes share, which a comparison of means keeps.

#include <filesystem>
#include <string>
#include <vector>

namespace hydestoc {

struct PairedDifference {
  std::string metric;  ///< "miss_m" or "td_speed_mps"
  std::size_t pairs = 0;
  double mean = 0.0;        ///< mean of (run - base)
  double half_width = 0.0;  ///< of its 95 % interval (normal approximation)
  double better = 0.0;      ///< share of pairs where run < base
};

/// Miss and touchdown speed of `run` against `base` (run folders with an
/// episodes.csv). Refused, naming the folders, when they hold other
/// episodes or other seeds: those are not pairs.
std::vector<PairedDifference> paired_difference(const std::filesystem::path& base,
                                                const std::filesystem::path& run);

}  // namespace hydestoc
