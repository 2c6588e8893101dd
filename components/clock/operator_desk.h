#pragma once

// Operator requests (hydestoc-ctl's Control) answered for a clock: each
// request judged, scheduled where it applies, and acknowledged once (a
// resend of a request gets the same answer, and is scheduled once).

#include <cstdint>
#include <functional>
#include <map>
#include <string>

#include "components/arbiter/arbiter.h"
#include "components/bus/node_runtime.h"
#include "components/bus/topic_traits.h"
#include "components/clock/change_schedule.h"

namespace hydestoc {

class OperatorDesk {
 public:
  explicit OperatorDesk(bus::NodeRuntime& node);
  /// Answers the requests that came: `refusal` says why a change cannot be
  /// made ("" if it can); an accepted one goes into `schedule` (one for now:
  /// from `episode` at `next_step`).
  void answer(const std::function<std::string(const ArbiterChange&)>& refusal,
              ChangeSchedule& schedule, std::uint32_t episode, std::int64_t next_step);

 private:
  bus::NodeRuntime& node_;
  bus::Reader<hydestoc_msg_Control> control_reader_;
  bus::Writer<hydestoc_msg_ControlAck> ack_writer_;
  std::map<std::uint64_t, hydestoc_msg_ControlAck> answered_;  ///< by request id
};

}  // namespace hydestoc
