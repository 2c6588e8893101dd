#pragma once

// Samples of one stepped topic, kept by (episode, step) so that a node takes
// the sample of the step it is working on, never "the latest", and only
// from the participant that the roster lists for its sender
// (roster_senders.h). Samples of another rig are refused and counted; so are
// samples the caller's validation rejects, and those of a step that came
// from any other participant than its sender (foreign()).
// Its entries come from a pool of its own: what an episode start drops is
// used again for the next episode's steps, so that a steady step
// allocates nothing (tests/realtime).

#include <algorithm>
#include <cstdint>
#include <map>
#include <memory_resource>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "components/bus/dds.h"

namespace hydestoc::bus {

/// (campaign, episode, step).
using StepKey = std::tuple<std::uint32_t, std::uint32_t, std::int64_t>;

/// The key of any stepped message.
template <typename T>
StepKey step_key(const T& m) {
  return {m.campaign, m.episode, m.step};
}

/// Not copyable or movable (its pool).
template <typename T, typename Key = StepKey>
class StepCache {
 public:
  StepCache() = default;
  StepCache(const StepCache&) = delete;
  StepCache& operator=(const StepCache&) = delete;

  /// Takes everything `reader` (a Reader<T>, or anything with its
  /// take_all() and writer_participant()) has; `key_of` gives a sample's
  /// key and `accept` validates it (a refused sample is counted, never
  /// stored).
  template <typename SampleReader, typename KeyOf, typename Accept>
  void take_from(SampleReader& reader, std::uint32_t rig, KeyOf key_of, Accept accept) {
    for (const Taken<T>& t : reader.take_all()) {
      if (!t.valid)
        continue;
      if (t.sample.rig != rig || !accept(t.sample)) {
        ++refused_;
        continue;
      }
      const std::optional<ParticipantKey> from = reader.writer_participant(t.writer);
      std::pmr::vector<Entry>& entries = samples_[key_of(t.sample)];
      const auto same = std::find_if(entries.begin(), entries.end(),
                                     [&](const Entry& e) { return e.from == from; });
      if (same != entries.end())
        same->sample = t.sample;
      else
        entries.push_back(Entry{t.sample, from});
    }
    // A member that is not on the roster never starts an episode, so it
    // never drops samples: bound what it keeps (an acting member's episode
    // is far below this).
    while (samples_.size() > kMaxSamples)
      samples_.erase(samples_.begin());
  }
  /// The sample of `key` from `sender`; null while there is none, or no
  /// sender is known (the roster that lists it has not come yet). Once it
  /// is there, the key's samples from other participants are dropped and
  /// counted as foreign.
  const T* find(const Key& key, const std::optional<ParticipantKey>& sender) {
    const auto it = samples_.find(key);
    if (!sender || it == samples_.end())
      return nullptr;
    std::pmr::vector<Entry>& entries = it->second;
    const auto own = std::find_if(entries.begin(), entries.end(),
                                  [&](const Entry& e) { return e.from == sender; });
    if (own == entries.end())
      return nullptr;
    if (entries.size() > 1) {
      foreign_ += static_cast<std::int64_t>(entries.size() - 1);
      Entry kept = *own;
      entries = {std::move(kept)};
    }
    return &entries.front().sample;
  }
  /// At the start of `episode` of `campaign`: drops that campaign's samples
  /// of earlier episodes. Another campaign's samples stay, since this member
  /// may yet go over to it: of two clocks started at once, a member can
  /// begin the one that stops first and then the other, whose first steps
  /// may have come already (campaign ids are random, so "sorts before" says
  /// nothing across campaigns). At most kOtherCampaignSamples of them are
  /// kept, the lowest keys going first.
  void start_episode(std::uint32_t campaign, std::uint32_t episode) {
    std::size_t others = 0;
    std::erase_if(samples_, [&](const auto& entry) {
      const Key& k = entry.first;
      if (std::get<0>(k) != campaign)
        return ++others, false;
      return std::get<1>(k) < episode;
    });
    for (auto it = samples_.begin(); others > kOtherCampaignSamples && it != samples_.end();) {
      if (std::get<0>(it->first) == campaign) {
        ++it;
        continue;
      }
      it = samples_.erase(it);
      --others;
    }
  }
  static constexpr std::size_t kOtherCampaignSamples = 4096;
  static constexpr std::size_t kMaxSamples = 4 * kOtherCampaignSamples;
  void clear() { samples_.clear(); }
  std::int64_t refused() const { return refused_; }
  /// Samples of a step that came from another participant than its sender.
  std::int64_t foreign() const { return foreign_; }

 private:
  struct Entry {
    T sample;
    std::optional<ParticipantKey> from;  ///< none: its writer was never seen matched
  };
  std::pmr::unsynchronized_pool_resource pool_;  ///< before samples_, which it outlives
  std::pmr::map<Key, std::pmr::vector<Entry>> samples_{&pool_};
  std::int64_t refused_ = 0;
  std::int64_t foreign_ = 0;
};

}  // namespace hydestoc::bus
