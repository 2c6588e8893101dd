#pragma once

// What Membership hears and says, apart from how: the members' Hello and
// StepDone samples, each with the participant it came from, and the roster
// it publishes. The clock's transport is DDS (DdsMembershipTransport); a
// test's is a few vectors, so that admission, the roster's limits and the
// watchdog's blame are tested in one process.

#include <cstdint>
#include <optional>
#include <vector>

#include "components/bus/node_runtime.h"
#include "components/bus/topic_traits.h"

namespace hydestoc {

/// A sample and the participant that wrote it (none: its writer is gone).
template <typename T>
struct Heard {
  T sample;
  std::optional<bus::ParticipantKey> from;
};

class MembershipTransport {
 public:
  virtual ~MembershipTransport() = default;
  /// The rig it serves: samples of other rigs are ignored.
  virtual std::uint32_t rig() const = 0;
  /// The announcements and step reports that came in since the last take.
  virtual std::vector<Heard<hydestoc_msg_Hello>> take_hellos() = 0;
  virtual std::vector<Heard<hydestoc_msg_StepDone>> take_done() = 0;
  virtual void publish(const hydestoc_msg_Roster& roster) = 0;
};

/// The transport of the DDS rig's clock: readers and a writer on its
/// participant, their conditions on its waitset.
class DdsMembershipTransport : public MembershipTransport {
 public:
  explicit DdsMembershipTransport(bus::NodeRuntime& node);

  std::uint32_t rig() const override { return node_.rig(); }
  std::vector<Heard<hydestoc_msg_Hello>> take_hellos() override;
  std::vector<Heard<hydestoc_msg_StepDone>> take_done() override;
  void publish(const hydestoc_msg_Roster& roster) override { roster_writer_.write(roster); }

 private:
  bus::NodeRuntime& node_;
  bus::Writer<hydestoc_msg_Roster> roster_writer_;
  bus::Reader<hydestoc_msg_Hello> hello_reader_;
  bus::Reader<hydestoc_msg_StepDone> done_reader_;
};

}  // namespace hydestoc
