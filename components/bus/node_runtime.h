#pragma once

#include <atomic>
#include <cstdint>

#include "components/bus/dds.h"
#include "components/bus/stop_signal.h"

namespace hydestoc::bus {

/// What every node process owns, built in the order that matters: the stop
/// signal first (so Cyclone's threads inherit the blocked signals), then
/// the participant on the rig's domain and the waitset that SIGINT/SIGTERM
/// wake. Not copyable or movable.
class NodeRuntime {
 public:
  explicit NodeRuntime(std::uint32_t rig)
      : stop_([this] {
          if (WaitSet* w = waitset_ptr_.load())
            w->stop();
        }),
        participant_(rig),
        waitset_(participant_) {
    waitset_ptr_.store(&waitset_);
  }
  NodeRuntime(const NodeRuntime&) = delete;
  NodeRuntime& operator=(const NodeRuntime&) = delete;

  const Participant& participant() const { return participant_; }
  WaitSet& waitset() { return waitset_; }
  const StopSignal& stop() const { return stop_; }
  std::uint32_t rig() const { return participant_.rig(); }

 private:
  std::atomic<WaitSet*> waitset_ptr_{nullptr};
  StopSignal stop_;
  Participant participant_;
  WaitSet waitset_;
};

}  // namespace hydestoc::bus
