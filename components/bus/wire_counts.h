#pragma once

// How many entries of a sample's bounded list a reader takes: the count the
// sample gives, never past the list's bound in idl/lander.idl (a malformed
// count reads no further). The clock never writes more: it refuses a source
// past kMaxSources by name (components/clock/membership.h).

#include <algorithm>
#include <cstdint>

#include "lander.h"

namespace hydestoc::bus {

inline std::uint32_t source_count(const hydestoc_msg_Tick& tick) {
  return std::min<std::uint32_t>(tick.source_count, hydestoc_msg_kMaxSources);
}

inline std::uint32_t member_count(const hydestoc_msg_Roster& roster) {
  return std::min<std::uint32_t>(roster.count, hydestoc_msg_kMaxRosterMembers);
}

}  // namespace hydestoc::bus
