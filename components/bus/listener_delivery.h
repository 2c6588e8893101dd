#pragma once

// Samples handled in the thread that receives them. Waiting on a waitset
// costs two thread wake-ups per sample: Cyclone's receive thread, which
// stores it, then the waiter. A data-available listener on each reader runs
// the handler in the receive thread itself: one wake-up per hop of the
// lockstep chain (docs/results/dds-lockstep-rate.md has the measurement).

#include <dds/dds.h>

#include <exception>
#include <functional>
#include <mutex>
#include <vector>

#include "components/bus/dds.h"

namespace hydestoc::bus {

/// While it lives, `on_data` is called whenever a reader whose read
/// condition is attached to `waitset` has data or a writer matches or
/// leaves it, in the thread that delivered it, and the waitset wakes only
/// on stop(). Calls never overlap and none is lost: one asked for from
/// another thread while a call runs makes the running one go round again.
/// `on_data` must not write a topic that this participant reads: Cyclone
/// delivers such a write in the writing thread and waits there for the
/// call in progress (no node reads what it writes). An exception from
/// `on_data` stops the waitset; rethrow_failure() throws it where the
/// waiting is done.
class ListenerDelivery {
 public:
  /// The conditions attached to `waitset` must be read conditions.
  ListenerDelivery(WaitSet& waitset, std::function<void()> on_data);
  /// Removes the listeners, after a call in progress has returned; the
  /// conditions stay detached.
  ~ListenerDelivery();
  ListenerDelivery(const ListenerDelivery&) = delete;
  ListenerDelivery& operator=(const ListenerDelivery&) = delete;

  /// Calls `on_data` now, as a listener does: for what came before the
  /// listeners were set (setting one clears the reader's status).
  void deliver();
  /// Throws what `on_data` threw, if it did.
  void rethrow_failure();

 private:
  static void on_data_available(dds_entity_t reader, void* self);
  static void on_matched(dds_entity_t reader, const dds_subscription_matched_status_t status,
                         void* self);
  void remove_listeners();

  WaitSet& waitset_;
  std::function<void()> on_data_;
  std::vector<dds_entity_t> readers_;  ///< those with this listener
  std::mutex mutex_;
  bool running_ = false;  ///< a call of on_data_ is under way
  bool again_ = false;    ///< asked for during that call
  std::exception_ptr failure_;
};

}  // namespace hydestoc::bus
