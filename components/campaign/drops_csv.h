#pragma once

// drops.csv: the guidance commands a campaign under the overrun policy hold
// flew without (lockstep_clock.h), one row per (episode, step, source). The
// clock writes it; hydestoc-mc --drops reads it back, so that the local rig
// flies the same episodes without the same commands: the hold run's bytes.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "components/rig/local_rig.h"

namespace hydestoc {

struct DroppedCommand {
  std::uint64_t episode = 0;
  std::int64_t step = 0;
  std::string source;
};

/// The file's text: "episode,step,source" and the rows in the order given.
std::string drops_csv_text(const std::vector<DroppedCommand>& drops);

/// Reads a drops.csv; refused (InputError, naming the file and row) where a
/// field is not what the header says, or a row is repeated.
DroppedCommands read_drops_csv(const std::filesystem::path& file);

}  // namespace hydestoc
