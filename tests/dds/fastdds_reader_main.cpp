// hydestoc-test-fastdds-reader: a Fast DDS reader of one topic, standing
// in for a ROS 2 node (Debian 12 has no ROS 2; rmw_fastrtps is Fast DDS):
// it asks for the topic and type by the names ROS 2 gives them, keyless as
// ROS's types are, over loopback only, and writes each sample's serialized
// bytes (encapsulation header included) as a hex line, until SIGTERM.
//   hydestoc-test-fastdds-reader DOMAIN TOPIC TYPE OUT_FILE MATCHED_FILE
// MATCHED_FILE appears once a writer is matched.

#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fmt/format.h>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <atomic>
#include <csignal>
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

using Bytes = std::vector<std::uint8_t>;

// A type that keeps each sample's bytes as they arrived.
class RawType : public fdds::TopicDataType {
 public:
  explicit RawType(const std::string& name) {
    setName(name.c_str());
    m_typeSize = 64 * 1024;
    m_isGetKeyDefined = false;
    auto_fill_type_object(false);
    auto_fill_type_information(false);
  }
  bool serialize(void* data, rtps::SerializedPayload_t* payload) override {
    const auto* bytes = static_cast<const Bytes*>(data);
    if (bytes->size() > payload->max_size)
      return false;
    std::copy(bytes->begin(), bytes->end(), payload->data);
    payload->length = static_cast<std::uint32_t>(bytes->size());
    return true;
  }
  bool deserialize(rtps::SerializedPayload_t* payload, void* data) override {
    static_cast<Bytes*>(data)->assign(payload->data, payload->data + payload->length);
    return true;
  }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    return [data] { return static_cast<std::uint32_t>(static_cast<Bytes*>(data)->size()); };
  }
  void* createData() override { return new Bytes(); }
  void deleteData(void* data) override { delete static_cast<Bytes*>(data); }
  bool getKey(void*, rtps::InstanceHandle_t*, bool) override { return false; }
};

class Matched : public fdds::DataReaderListener {
 public:
  explicit Matched(std::string file) : file_(std::move(file)) {}
  void on_subscription_matched(fdds::DataReader*,
                               const fdds::SubscriptionMatchedStatus& status) override {
    if (status.current_count > 0)
      std::ofstream(file_) << "matched\n";
  }

 private:
  std::string file_;
};

std::atomic<bool> stop{false};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    fmt::print(stderr, "usage: {} DOMAIN TOPIC TYPE OUT_FILE MATCHED_FILE\n", argv[0]);
    return 2;
  }
  std::signal(SIGTERM, [](int) { stop = true; });
  std::signal(SIGINT, [](int) { stop = true; });
  fdds::DomainParticipantQos qos;
  // Loopback only: UDP on 127.0.0.1, no multicast, discovery by unicast
  // to the Cyclone participants' ports there.
  qos.transport().use_builtin_transports = false;
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.push_back("127.0.0.1");
  qos.transport().user_transports.push_back(udp);
  auto& builtin = qos.wire_protocol().builtin;
  builtin.avoid_builtin_multicast = true;
  builtin.metatrafficMulticastLocatorList.clear();
  rtps::Locator_t peer;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, 127, 0, 0, 1);
  builtin.initialPeersList.push_back(peer);
  builtin.discovery_config.leaseDuration_announcementperiod =
      eprosima::fastrtps::Duration_t(0, 200000000);
  const int domain = std::stoi(argv[1]);
  fdds::DomainParticipant* participant =
      fdds::DomainParticipantFactory::get_instance()->create_participant(domain, qos);
  if (participant == nullptr) {
    fmt::print(stderr, "no participant on domain {}\n", domain);
    return 1;
  }
  fdds::TypeSupport type(new RawType(argv[3]));
  type.register_type(participant);
  fdds::Topic* topic = participant->create_topic(argv[2], argv[3], fdds::TOPIC_QOS_DEFAULT);
  fdds::Subscriber* subscriber = participant->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  fdds::DataReaderQos reader_qos = fdds::DATAREADER_QOS_DEFAULT;
  reader_qos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  reader_qos.durability().kind = fdds::TRANSIENT_LOCAL_DURABILITY_QOS;
  reader_qos.history().kind = fdds::KEEP_ALL_HISTORY_QOS;
  // Keyless: one instance, which may hold every sample (Fast DDS's default
  // of 400 per instance refuses the rest while the reader is behind).
  reader_qos.resource_limits().max_samples = 100000;
  reader_qos.resource_limits().max_instances = 1;
  reader_qos.resource_limits().max_samples_per_instance = 100000;
  reader_qos.resource_limits().allocated_samples = 1000;
  Matched matched(argv[5]);
  fdds::DataReader* reader = subscriber->create_datareader(topic, reader_qos, &matched);
  if (topic == nullptr || reader == nullptr) {
    fmt::print(stderr, "no reader of {} ({})\n", argv[2], argv[3]);
    return 1;
  }
  std::ofstream out(argv[4]);
  Bytes sample;
  fdds::SampleInfo info;
  auto take = [&] {
    while (reader->take_next_sample(&sample, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data)
        continue;
      std::string hex;
      for (std::uint8_t b : sample)
        hex += fmt::format("{:02X}", b);
      out << hex << '\n';
    }
    out.flush();
  };
  while (!stop) {
    reader->wait_for_unread_message(eprosima::fastrtps::Duration_t(0, 200000000));
    take();
  }
  take();
  participant->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
  return 0;
}
