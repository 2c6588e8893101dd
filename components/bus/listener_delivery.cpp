#include "components/bus/listener_delivery.h"

namespace hydestoc::bus {

ListenerDelivery::ListenerDelivery(WaitSet& waitset, std::function<void()> on_data)
    : waitset_(waitset), on_data_(std::move(on_data)) {
  dds_listener_t* listener = dds_create_listener(this);
  dds_lset_data_available(listener, &ListenerDelivery::on_data_available);
  // A writer that comes or goes changes what a sample already there means
  // (a clock that has gone no longer holds a member).
  dds_lset_subscription_matched(listener, &ListenerDelivery::on_matched);
  try {
    for (const dds_entity_t condition : std::vector<dds_entity_t>(waitset_.conditions())) {
      const dds_entity_t reader = check(dds_get_parent(condition), "dds_get_parent");
      check(dds_set_listener(reader, listener), "dds_set_listener");
      readers_.push_back(reader);
      waitset_.detach(condition);
    }
  } catch (...) {
    dds_delete_listener(listener);
    remove_listeners();
    throw;
  }
  dds_delete_listener(listener);
}

ListenerDelivery::~ListenerDelivery() {
  remove_listeners();
}

void ListenerDelivery::remove_listeners() {
  for (const dds_entity_t reader : readers_)
    dds_set_listener(reader, nullptr);  // returns once a call in progress has
  readers_.clear();
}

void ListenerDelivery::on_data_available(dds_entity_t /*reader*/, void* self) {
  static_cast<ListenerDelivery*>(self)->deliver();
}

void ListenerDelivery::on_matched(dds_entity_t /*reader*/,
                                  const dds_subscription_matched_status_t /*status*/, void* self) {
  static_cast<ListenerDelivery*>(self)->deliver();
}

void ListenerDelivery::deliver() {
  {
    const std::lock_guard lock(mutex_);
    if (running_ || failure_) {
      again_ = true;
      return;
    }
    running_ = true;
  }
  for (;;) {
    try {
      on_data_();
    } catch (...) {
      const std::lock_guard lock(mutex_);
      failure_ = std::current_exception();
      running_ = false;
      waitset_.stop();
      return;
    }
    const std::lock_guard lock(mutex_);
    if (!again_) {
      running_ = false;
      return;
    }
    again_ = false;
  }
}

void ListenerDelivery::rethrow_failure() {
  const std::lock_guard lock(mutex_);
  if (failure_)
    std::rethrow_exception(failure_);
}

}  // namespace hydestoc::bus
