#pragma once

// A member's own execution time of each step it completes, sent to the
// clock in batches (ExecutionTimes, idl/lander.idl) off the steps' path:
// a full batch after the step that filled it is reported, the rest at the
// episode's end, before the next episode's StepDone(-1), once the member
// has been idle a while (a paced campaign's last episode: its members
// never learn that it ended), or when it leaves. Steps of a batch are
// consecutive; a gap, or another episode, starts a new one.

#include <chrono>
#include <cstdint>
#include <string>

#include "components/bus/dds.h"
#include "components/bus/topic_traits.h"

namespace hydestoc::bus {

class ExecutionBatch {
 public:
  using Clock = std::chrono::steady_clock;
  /// Idle this long with times held: they are sent.
  static constexpr auto kIdle = std::chrono::milliseconds(500);

  ExecutionBatch(const Participant& participant, const std::string& member, const std::string& role,
                 const std::string& source);
  /// Step `step` of `campaign`'s `episode` took `took` (saturated at 2^32-1 ns).
  void add(std::uint32_t campaign, std::uint32_t episode, std::int64_t step, Clock::duration took);
  /// Sends the batch if it is full.
  void send_full();
  /// Sends what is held.
  void send_all();
  /// Sends what is held if nothing was added for kIdle.
  void send_if_idle();

 private:
  Writer<hydestoc_msg_ExecutionTimes> writer_;
  hydestoc_msg_ExecutionTimes batch_{};
  Clock::time_point last_add_;
};

}  // namespace hydestoc::bus
