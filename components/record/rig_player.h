#pragma once

// Plays a recording's stepped samples (states, measurements, winds,
// guidance and actuator commands) back into a rig, each decoded against the
// IDL and written as the node that sent it wrote it, so the rig carries the
// same bytes again. The rest (membership, the clock's topics, results) is
// never played: a replay must not drive a rig's members. Replayed samples
// name their recorded campaign, which no live clock has, so members take
// them for none of their own.

#include <chrono>

#include "components/bus/dds.h"
#include "components/bus/topic_traits.h"
#include "components/record/bag.h"

namespace hydestoc::record {

class RigPlayer {
 public:
  explicit RigPlayer(const bus::Participant& participant);
  /// Whether every writer has matched a reader before `timeout` passes.
  bool wait_for_readers(std::chrono::milliseconds timeout) const;
  /// Writes `message` if it is a stepped sample; returns whether it was.
  bool play(const BagMessage& message);
  /// Blocks (bounded) until every reader has every sample written so far;
  /// false if `timeout` passed first. (A write blocks, rather than drops,
  /// while readers lag.)
  bool wait_for_acks(std::chrono::milliseconds timeout) const;

 private:
  bus::Writer<hydestoc_msg_VehicleState> states_;
  bus::Writer<hydestoc_msg_Measurement> measurements_;
  bus::Writer<hydestoc_msg_WindForce> winds_;
  bus::Writer<hydestoc_msg_GuidanceCommand> guidance_;
  bus::Writer<hydestoc_msg_ActuatorCommand> commands_;
};

}  // namespace hydestoc::record
