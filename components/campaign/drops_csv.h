#pragma once

// drops.csv: the guidance commands a campaign under the overrun policy hold
// flew without (lockstep_clock.h), one row per (episode, step, source). The
// clock writes it; hydestoc-mc --drops reads it back, so that the local rig
// flies the same episodes without the same commands: the hold run's bytes.

#include <cstdint>
#include <filesystem>
#include <string>

#include "components/rig/local_rig.h"

namespace hydestoc {

/// The file's text: "episode,step,source", then a row per drop in order
/// of episode and step, a step's sources in the order given.
std::string drops_csv_text(const DroppedCommands& drops);

/// Reads a drops.csv; refused (InputError, naming the file and row) where a
/// field is not what the header says, or a row is repeated.
DroppedCommands read_drops_csv(const std::filesystem::path& file);

}  // namespace hydestoc
