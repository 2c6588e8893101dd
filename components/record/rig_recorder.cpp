#include "components/record/rig_recorder.h"

#include <dds/ddsi/ddsi_serdata.h>

#include <algorithm>
#include <string_view>

#include "components/bus/topic_traits.h"

namespace hydestoc::record {

std::vector<BagTopic> rig_bag_topics() {
  std::vector<BagTopic> topics;
  for (const bus::RigTopic& t : bus::rig_topics()) {
    topics.push_back(BagTopic{bus::ros_topic_name(t.name), bus::ros_type_name(t.type_name),
                              bus::offered_qos_profiles(t.qos)});
  }
  return topics;
}

RigRecorder::RigRecorder(const bus::Participant& participant, BagWriter& bag) : bag_(bag) {
  for (const bus::RigTopic& t : bus::rig_topics()) {
    Stream s;
    s.topic = bus::Entity(bus::detail::make_topic(participant, t.descriptor, t.name));
    bus::TopicQos qos = t.qos;
    qos.keep_all = true;
    dds_qos_t* q = bus::detail::make_qos(qos);
    const dds_entity_t reader = dds_create_reader(participant.get(), s.topic.get(), q, nullptr);
    dds_delete_qos(q);
    s.reader = bus::Entity(bus::check(reader, "dds_create_reader"));
    s.condition = bus::Entity(
        bus::check(dds_create_readcondition(reader, DDS_ANY_STATE), "dds_create_readcondition"));
    streams_.push_back(std::move(s));
  }
}

std::uint32_t RigRecorder::matched(const char* topic) const {
  const std::vector<bus::RigTopic>& topics = bus::rig_topics();
  for (std::size_t i = 0; i < topics.size(); ++i) {
    if (std::string_view(topics[i].name) != topic)
      continue;
    dds_subscription_matched_status_t status{};
    bus::check(dds_get_subscription_matched_status(streams_[i].reader.get(), &status),
               "dds_get_subscription_matched_status");
    return status.current_count;
  }
  return 0;
}

std::uint32_t RigRecorder::members_matched() const {
  return std::min(matched(bus::TopicTraits<hydestoc_msg_Hello>::kName),
                  matched(bus::TopicTraits<hydestoc_msg_StepDone>::kName));
}

void RigRecorder::attach(bus::WaitSet& waitset) const {
  for (const Stream& s : streams_)
    waitset.attach(s.condition.get());
}

std::size_t RigRecorder::take_all() {
  constexpr std::uint32_t kBatch = 64;
  std::size_t taken = 0;
  std::vector<std::uint8_t> bytes;
  for (std::size_t topic = 0; topic < streams_.size(); ++topic) {
    for (;;) {
      ddsi_serdata* samples[kBatch];
      dds_sample_info_t infos[kBatch];
      const dds_return_t n = bus::check(
          dds_takecdr(streams_[topic].reader.get(), samples, kBatch, infos, DDS_ANY_STATE),
          "dds_takecdr");
      const std::int64_t now = dds_time();
      for (dds_return_t i = 0; i < n; ++i) {
        if (infos[i].valid_data) {  // not a mere dispose or unregister
          bytes.resize(ddsi_serdata_size(samples[i]));
          ddsi_serdata_to_ser(samples[i], 0, bytes.size(), bytes.data());
          bag_.add(topic, now, bytes);
          ++taken;
        }
        ddsi_serdata_unref(samples[i]);
      }
      if (n < static_cast<dds_return_t>(kBatch))
        break;
    }
  }
  return taken;
}

}  // namespace hydestoc::record
