#pragma once

// Which live changes reach the arbiter at which step. Sources: the
// campaign's own --switch-at (a step of every episode, as on the local rig)
// and operator requests: at the next step boundary (and from then on), at
// step N of every episode, or from episode E on (at its step 0).

#include <cstdint>
#include <optional>
#include <vector>

#include "components/arbiter/arbiter.h"

namespace hydestoc {

class ChangeSchedule {
 public:
  /// At step `step` of every episode.
  void add_every_episode(std::int64_t step, const ArbiterChange& change);
  /// From (episode, step) on: there, and at step 0 of every later episode.
  void add_from(std::uint32_t episode, std::int64_t step, const ArbiterChange& change);
  /// The merged change for step `step` of `episode` (later ones win), if any.
  std::optional<ArbiterChange> at(std::uint32_t episode, std::int64_t step) const;

 private:
  struct Entry {
    bool every_episode = false;
    std::uint32_t episode = 0;
    std::int64_t step = 0;
    ArbiterChange change;
  };
  std::vector<Entry> entries_;
};

}  // namespace hydestoc
