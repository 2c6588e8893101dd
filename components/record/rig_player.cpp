#include "components/record/rig_player.h"

#include <fmt/format.h>

#include <thread>

#include "components/bus/topic_traits.h"
#include "components/record/wire_decode.h"

namespace hydestoc::record {
namespace {

bool matched(dds_entity_t writer) {
  dds_publication_matched_status_t status{};
  bus::check(dds_get_publication_matched_status(writer, &status),
             "dds_get_publication_matched_status");
  return status.current_count > 0;
}

// The topic's QoS, but keeping every sample until every reader has it: the
// player writes faster than the lockstep, and a writer that kept only the
// last few could lose one a reader asks again for.
template <typename T>
bus::TopicQos lossless() {
  bus::TopicQos qos = bus::TopicTraits<T>::qos();
  qos.keep_all = true;
  return qos;
}

}  // namespace

RigPlayer::RigPlayer(const bus::Participant& participant)
    : states_(participant, lossless<hydestoc_msg_VehicleState>()),
      measurements_(participant, lossless<hydestoc_msg_Measurement>()),
      winds_(participant, lossless<hydestoc_msg_WindForce>()),
      guidance_(participant, lossless<hydestoc_msg_GuidanceCommand>()),
      commands_(participant, lossless<hydestoc_msg_ActuatorCommand>()) {}

bool RigPlayer::wait_for_readers(std::chrono::milliseconds timeout) const {
  const auto end = std::chrono::steady_clock::now() + timeout;
  for (;;) {
    if (matched(states_.get()) && matched(measurements_.get()) && matched(winds_.get()) &&
        matched(guidance_.get()) && matched(commands_.get()))
      return true;
    if (std::chrono::steady_clock::now() >= end)
      return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

bool RigPlayer::play(const BagMessage& m) {
  const std::string what = fmt::format("message {} ({})", m.id, m.topic.name);
  if (m.topic.name == bus::ros_topic_of<hydestoc_msg_VehicleState>())
    states_.write(decode_vehicle_state(m.data, what));
  else if (m.topic.name == bus::ros_topic_of<hydestoc_msg_Measurement>())
    measurements_.write(decode_measurement(m.data, what));
  else if (m.topic.name == bus::ros_topic_of<hydestoc_msg_WindForce>())
    winds_.write(decode_wind_force(m.data, what));
  else if (m.topic.name == bus::ros_topic_of<hydestoc_msg_GuidanceCommand>())
    guidance_.write(decode_guidance_command(m.data, what));
  else if (m.topic.name == bus::ros_topic_of<hydestoc_msg_ActuatorCommand>())
    commands_.write(decode_actuator_command(m.data, what));
  else
    return false;
  return true;
}

bool RigPlayer::wait_for_acks(std::chrono::milliseconds timeout) const {
  // Each in turn: a late one still gets its own `timeout`.
  bool all = states_.wait_for_acks(timeout);
  all = measurements_.wait_for_acks(timeout) && all;
  all = winds_.wait_for_acks(timeout) && all;
  all = guidance_.wait_for_acks(timeout) && all;
  return commands_.wait_for_acks(timeout) && all;
}

}  // namespace hydestoc::record
