#pragma once

#include <atomic>
#include <functional>
#include <thread>

namespace hydestoc::bus {

/// Turns SIGINT and SIGTERM into a call of `on_stop` on a thread of its own
/// (the C API is not async-signal-safe, so nothing runs in a handler).
/// Construct it before any DDS entity, so that Cyclone's threads inherit
/// the blocked signals. Not copyable or movable.
class StopSignal {
 public:
  explicit StopSignal(std::function<void()> on_stop);
  ~StopSignal();
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;
  bool requested() const { return requested_.load(); }

 private:
  std::function<void()> on_stop_;
  std::atomic<bool> requested_{false};
  std::atomic<bool> quitting_{false};
  std::thread waiter_;
};

}  // namespace hydestoc::bus
