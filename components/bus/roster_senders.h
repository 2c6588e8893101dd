#pragma once

// Who may send a member its stepped inputs: the participant its campaign's
// roster lists for each member (the one that announced it to the clock).
// A sample is taken from that participant only, so a process writing under
// a member's name, or in a role it does not hold, changes nothing: DDS
// permissions work per topic, not per sample, so this check is the suite's.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "components/bus/dds.h"
#include "lander.h"

namespace hydestoc::bus {

/// Copyable; empty until the first roster.
class RosterSenders {
 public:
  /// Replaces what is known with `roster`'s members.
  void update(const hydestoc_msg_Roster& roster);
  /// The participant of the member that holds `role` (dynamics, sensor,
  /// wind, arbiter); none if no listed member does.
  std::optional<ParticipantKey> of_role(std::string_view role) const;
  /// The participant of the member named `member`; none if unlisted.
  std::optional<ParticipantKey> of_member(std::string_view member) const;

 private:
  struct Entry {
    std::string member, role;
    std::optional<ParticipantKey> participant;
  };
  std::vector<Entry> entries_;
};

}  // namespace hydestoc::bus
