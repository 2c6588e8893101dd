#pragma once

// The thin C++ layer over Cyclone DDS's C API: move-only owners of the
// entities (deleted in the destructor, never throwing), typed readers and
// writers, a waitset, and one return-code check that names the call.
//
// QoS, per topic (topic_traits.h says which): every topic is RELIABLE, so a
// step's sample is never lost; TRANSIENT_LOCAL with KEEP_LAST history where
// a member that joins late needs the last sample of each key (membership,
// the roster, the episode start and the stepped data a swapped-in guidance
// process reads at its first step; Cyclone keeps durability_service's
// depth, 1, for a late joiner); history depth 16 per instance, more than
// the one step in flight the lockstep protocol allows (readers keep all
// until taken: see Reader's constructor).

#include <dds/dds.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hydestoc::bus {

/// Throws std::runtime_error "<what>: <Cyclone's message>" for a negative
/// return code; returns it otherwise.
dds_return_t check(dds_return_t code, const char* what);

/// Owns one DDS entity. Move-only.
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  ~Entity();
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept;
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  dds_entity_t get() const { return handle_; }

 private:
  dds_entity_t handle_ = 0;
};

/// A participant's GUID: which process (participant) an endpoint belongs to.
using ParticipantKey = std::array<std::uint8_t, 16>;
/// 32 hex digits, as the roster carries it.
std::string participant_text(const ParticipantKey& key);
/// Parses participant_text(); none for anything else.
std::optional<ParticipantKey> parse_participant(const std::string& text);

/// Makes sure this process uses a loopback-only configuration: if
/// CYCLONEDDS_URI is unset, it is set to the shipped one.
void ensure_loopback_config();

/// A participant on the rig's own domain (domain id = rig id), so that
/// rigs on one host never see each other.
class Participant {
 public:
  explicit Participant(std::uint32_t rig);
  dds_entity_t get() const { return entity_.get(); }
  std::uint32_t rig() const { return rig_; }
  ParticipantKey key() const;

 private:
  std::uint32_t rig_;
  Entity entity_;
};

/// How a topic is delivered.
struct TopicQos {
  bool transient_local = false;
  int depth = 16;
  bool keep_all = false;  ///< keep every sample until taken or acknowledged (readers, a replay)
};

/// Per message type: its descriptor, topic name and QoS (topic_traits.h).
template <typename T>
struct TopicTraits;

template <typename T>
class Writer {
 public:
  explicit Writer(const Participant& participant);
  /// With other QoS than the topic's (the same durability, or readers refuse
  /// to match): a replay's KEEP_ALL writer, which blocks rather than drops.
  Writer(const Participant& participant, const TopicQos& qos);
  void write(const T& sample) const { check(dds_write(writer_.get(), &sample), "dds_write"); }
  /// Blocks (bounded) until every matched reader has acknowledged; false if
  /// `timeout` passed first.
  bool wait_for_acks(std::chrono::milliseconds timeout) const {
    return dds_wait_for_acks(writer_.get(), DDS_MSECS(timeout.count())) == DDS_RETCODE_OK;
  }
  dds_entity_t get() const { return writer_.get(); }

 private:
  Entity topic_;
  Entity writer_;
};

/// A sample taken from a reader, with what DDS said of it.
template <typename T>
struct Taken {
  T sample;
  bool valid = false;                ///< false: only an instance-state change
  dds_instance_handle_t writer = 0;  ///< the writer it came from
};

template <typename T>
class Reader {
 public:
  /// With `others_only` the reader never sees its own participant's
  /// samples (Cyclone's ignore-local), so it costs nothing per own write.
  explicit Reader(const Participant& participant, bool others_only = false);
  /// Takes everything available now.
  std::vector<Taken<T>> take_all();
  /// Whether `writer` (a Taken::writer) is still matched: false once its
  /// process has left or its lease has run out.
  bool writer_alive(dds_instance_handle_t writer) const;
  /// The participant `writer` (a Taken::writer) belongs to; none if it was
  /// never seen matched. Remembered, so a writer that has since left is
  /// still told.
  std::optional<ParticipantKey> writer_participant(dds_instance_handle_t writer) const;
  dds_entity_t get() const { return reader_.get(); }
  dds_entity_t condition() const { return condition_.get(); }

 private:
  Entity topic_;
  Entity reader_;
  Entity condition_;
  mutable std::map<dds_instance_handle_t, ParticipantKey> participants_;
};

/// Waits on the read conditions of readers, and on a guard condition that
/// stop() triggers (safe to call from a signal handler through the flag in
/// node_signals.h).
class WaitSet {
 public:
  explicit WaitSet(const Participant& participant);
  void attach(dds_entity_t condition);
  /// Blocks until something is attached has data, stop() or wake() is
  /// called, or `timeout` passes. Returns false on timeout.
  bool wait(std::chrono::nanoseconds timeout);
  void stop();
  /// Ends the wait in progress (or the next) once, so that the waiter
  /// looks at its timeout again; unlike stop(), it is cleared by the wait.
  void wake();
  dds_entity_t guard() const { return guard_.get(); }
  /// The conditions attached (besides the guard), in order.
  const std::vector<dds_entity_t>& conditions() const { return conditions_; }
  /// Detaches `condition` (attach() puts it back).
  void detach(dds_entity_t condition);

 private:
  Entity waitset_;
  Entity guard_;
  Entity wake_;
  std::vector<dds_entity_t> conditions_;
};

// --- implementation of the templates ---

namespace detail {
dds_entity_t make_topic(const Participant& p, const dds_topic_descriptor_t* descriptor,
                        const char* name);
dds_qos_t* make_qos(const TopicQos& q);
bool writer_matched(dds_entity_t reader, dds_instance_handle_t writer);
std::optional<ParticipantKey> matched_participant(dds_entity_t reader,
                                                  dds_instance_handle_t writer);
}  // namespace detail

template <typename T>
Writer<T>::Writer(const Participant& participant) : Writer(participant, TopicTraits<T>::qos()) {}

template <typename T>
Writer<T>::Writer(const Participant& participant, const TopicQos& topic_qos)
    : topic_(detail::make_topic(participant, TopicTraits<T>::descriptor(), TopicTraits<T>::kName)) {
  dds_qos_t* qos = detail::make_qos(topic_qos);
  const dds_entity_t writer = dds_create_writer(participant.get(), topic_.get(), qos, nullptr);
  dds_delete_qos(qos);
  writer_ = Entity(check(writer, "dds_create_writer"));
}

template <typename T>
Reader<T>::Reader(const Participant& participant, bool others_only)
    : topic_(detail::make_topic(participant, TopicTraits<T>::descriptor(), TopicTraits<T>::kName)) {
  // A reader keeps every sample until it is taken (StepCache bounds what is
  // kept after): with KEEP_LAST, another writer of the same key (an
  // impostor, a replay, the history a late-matched writer delivers at once)
  // could push the sender's own sample out before it is taken.
  TopicQos topic_qos = TopicTraits<T>::qos();
  topic_qos.keep_all = true;
  dds_qos_t* qos = detail::make_qos(topic_qos);
  if (others_only)
    dds_qset_ignorelocal(qos, DDS_IGNORELOCAL_PARTICIPANT);
  const dds_entity_t reader = dds_create_reader(participant.get(), topic_.get(), qos, nullptr);
  dds_delete_qos(qos);
  reader_ = Entity(check(reader, "dds_create_reader"));
  condition_ = Entity(
      check(dds_create_readcondition(reader_.get(), DDS_ANY_STATE), "dds_create_readcondition"));
}

template <typename T>
std::vector<Taken<T>> Reader<T>::take_all() {
  constexpr std::size_t kBatch = 32;
  std::vector<Taken<T>> out;
  T buffer[kBatch];
  void* samples[kBatch];
  dds_sample_info_t infos[kBatch];
  for (std::size_t i = 0; i < kBatch; ++i)
    samples[i] = &buffer[i];
  for (;;) {
    const dds_return_t n =
        check(dds_take(reader_.get(), samples, infos, kBatch, kBatch), "dds_take");
    for (dds_return_t i = 0; i < n; ++i) {
      out.push_back(Taken<T>{buffer[i], infos[i].valid_data, infos[i].publication_handle});
    }
    if (n < static_cast<dds_return_t>(kBatch))
      return out;
  }
}

template <typename T>
bool Reader<T>::writer_alive(dds_instance_handle_t writer) const {
  return detail::writer_matched(reader_.get(), writer);
}

template <typename T>
std::optional<ParticipantKey> Reader<T>::writer_participant(dds_instance_handle_t writer) const {
  const auto known = participants_.find(writer);
  if (known != participants_.end())
    return known->second;
  const std::optional<ParticipantKey> key = detail::matched_participant(reader_.get(), writer);
  if (key)
    participants_.emplace(writer, *key);
  return key;
}

}  // namespace hydestoc::bus
