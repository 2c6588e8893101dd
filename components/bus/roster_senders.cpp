#include "components/bus/roster_senders.h"

#include <algorithm>

#include "components/bus/wire_counts.h"

namespace hydestoc::bus {

void RosterSenders::update(const hydestoc_msg_Roster& roster) {
  entries_.clear();
  for (std::uint32_t i = 0; i < member_count(roster); ++i) {
    entries_.push_back(
        Entry{roster.members[i], roster.roles[i], parse_participant(roster.participants[i])});
  }
}

std::optional<ParticipantKey> RosterSenders::of_role(std::string_view role) const {
  const auto it = std::find_if(entries_.begin(), entries_.end(),
                               [&](const Entry& e) { return e.role == role; });
  return it == entries_.end() ? std::nullopt : it->participant;
}

std::optional<ParticipantKey> RosterSenders::of_member(std::string_view member) const {
  const auto it = std::find_if(entries_.begin(), entries_.end(),
                               [&](const Entry& e) { return e.member == member; });
  return it == entries_.end() ? std::nullopt : it->participant;
}

}  // namespace hydestoc::bus
