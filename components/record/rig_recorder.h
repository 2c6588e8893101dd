#pragma once

// Takes every sample of every topic of a rig, serialized as it came over
// the wire, into a bag. Its readers keep all history (nothing is lost while
// the bag writes) and take their own participant's samples too.

#include <vector>

#include "components/bus/dds.h"
#include "components/record/bag.h"

namespace hydestoc::record {

/// Every topic of a rig as a bag's topics, in bus::rig_topics()' order.
std::vector<BagTopic> rig_bag_topics();

class RigRecorder {
 public:
  RigRecorder(const bus::Participant& participant, BagWriter& bag);
  /// Attaches every reader's condition, so that `waitset` wakes for data.
  void attach(bus::WaitSet& waitset) const;
  /// Takes what has arrived into the bag; returns how many messages.
  std::size_t take_all();
  /// How many members' writers are matched: the smaller of the writers of
  /// announcements and of step reports (every member writes both).
  std::uint32_t members_matched() const;

 private:
  struct Stream {
    bus::Entity topic, reader, condition;
  };
  std::uint32_t matched(const char* topic) const;

  BagWriter& bag_;
  std::vector<Stream> streams_;
};

}  // namespace hydestoc::record
