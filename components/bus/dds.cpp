#include "components/bus/dds.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <iterator>
#include <stdexcept>

#include "components/bus/ros_names.h"
#include "sim/base/config_dir.h"
#include "sim/base/input_error.h"

namespace hydestoc::bus {

dds_return_t check(dds_return_t code, const char* what) {
  if (code < 0)
    throw std::runtime_error(fmt::format("{}: {}", what, dds_strretcode(code)));
  return code;
}

Entity::~Entity() {
  if (handle_ > 0)
    dds_delete(handle_);
}

Entity& Entity::operator=(Entity&& other) noexcept {
  if (this != &other) {
    if (handle_ > 0)
      dds_delete(handle_);
    handle_ = std::exchange(other.handle_, 0);
  }
  return *this;
}

void ensure_loopback_config() {
  const std::string file = "file://" + (shipped_config_dir() / "cyclonedds-loopback.xml").string();
  setenv("CYCLONEDDS_URI", file.c_str(), /*overwrite=*/0);
}

Participant::Participant(std::uint32_t rig) : rig_(rig) {
  if (rig > 230)
    throw std::invalid_argument(fmt::format("rig id {} is not in 0..230", rig));
  if (ros_names_on() && rig > kRosMaxDomain)
    throw InputError(
        fmt::format("--rig: {} is no ROS 2 domain (0..{}), which HYDESTOC_ROS_NAMES=1 needs", rig,
                    kRosMaxDomain));
  ensure_loopback_config();
  entity_ = Entity(check(dds_create_participant(static_cast<dds_domainid_t>(rig), nullptr, nullptr),
                         "dds_create_participant"));
}

namespace {

ParticipantKey key_of(const dds_guid_t& guid) {
  ParticipantKey key;
  std::copy(std::begin(guid.v), std::end(guid.v), key.begin());
  return key;
}

}  // namespace

ParticipantKey Participant::key() const {
  dds_guid_t guid;
  check(dds_get_guid(entity_.get(), &guid), "dds_get_guid");
  return key_of(guid);
}

std::string participant_text(const ParticipantKey& key) {
  std::string out;
  for (const std::uint8_t byte : key)
    out += fmt::format("{:02x}", byte);
  return out;
}

std::optional<ParticipantKey> parse_participant(const std::string& text) {
  if (text.size() != 32)
    return std::nullopt;
  ParticipantKey key;
  for (std::size_t i = 0; i < key.size(); ++i) {
    const char* first = text.data() + 2 * i;
    const auto [end, error] = std::from_chars(first, first + 2, key[i], 16);
    if (error != std::errc{} || end != first + 2)
      return std::nullopt;
  }
  return key;
}

namespace detail {

dds_entity_t make_topic(const Participant& p, const dds_topic_descriptor_t* descriptor,
                        const char* name) {
  return check(
      dds_create_topic(p.get(), descriptor, wire_topic_name(name).c_str(), nullptr, nullptr),
      "dds_create_topic");
}

dds_qos_t* make_qos(const TopicQos& q) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
  dds_qset_durability(qos,
                      q.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, q.keep_all ? DDS_HISTORY_KEEP_ALL : DDS_HISTORY_KEEP_LAST, q.depth);
  return qos;
}

bool writer_matched(dds_entity_t reader, dds_instance_handle_t writer) {
  dds_builtintopic_endpoint_t* data = dds_get_matched_publication_data(reader, writer);
  if (data == nullptr)
    return false;
  dds_builtintopic_free_endpoint(data);
  return true;
}

std::optional<ParticipantKey> matched_participant(dds_entity_t reader,
                                                  dds_instance_handle_t writer) {
  dds_builtintopic_endpoint_t* data = dds_get_matched_publication_data(reader, writer);
  if (data == nullptr)
    return std::nullopt;
  const ParticipantKey key = key_of(data->participant_key);
  dds_builtintopic_free_endpoint(data);
  return key;
}

}  // namespace detail

WaitSet::WaitSet(const Participant& participant)
    : waitset_(check(dds_create_waitset(participant.get()), "dds_create_waitset")),
      guard_(check(dds_create_guardcondition(participant.get()), "dds_create_guardcondition")),
      wake_(check(dds_create_guardcondition(participant.get()), "dds_create_guardcondition")) {
  check(dds_waitset_attach(waitset_.get(), guard_.get(), guard_.get()), "dds_waitset_attach");
  check(dds_waitset_attach(waitset_.get(), wake_.get(), wake_.get()), "dds_waitset_attach");
}

void WaitSet::attach(dds_entity_t condition) {
  check(dds_waitset_attach(waitset_.get(), condition, condition), "dds_waitset_attach");
  conditions_.push_back(condition);
}

void WaitSet::detach(dds_entity_t condition) {
  check(dds_waitset_detach(waitset_.get(), condition), "dds_waitset_detach");
  std::erase(conditions_, condition);
}

bool WaitSet::wait(std::chrono::nanoseconds timeout) {
  dds_attach_t triggered[8];
  const dds_return_t n =
      check(dds_waitset_wait(waitset_.get(), triggered, 8, timeout.count()), "dds_waitset_wait");
  bool woken = false;
  check(dds_take_guardcondition(wake_.get(), &woken), "dds_take_guardcondition");
  return n > 0;
}

void WaitSet::stop() {
  dds_set_guardcondition(guard_.get(), true);
}

void WaitSet::wake() {
  dds_set_guardcondition(wake_.get(), true);
}

}  // namespace hydestoc::bus
