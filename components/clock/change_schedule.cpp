#include "components/clock/change_schedule.h"

namespace hydestoc {

void ChangeSchedule::add_every_episode(std::int64_t step, const ArbiterChange& change) {
  entries_.push_back(Entry{true, 0, step, change});
}

void ChangeSchedule::add_from(std::uint32_t episode, std::int64_t step,
                              const ArbiterChange& change) {
  entries_.push_back(Entry{false, episode, step, change});
}

std::optional<ArbiterChange> ChangeSchedule::at(std::uint32_t episode, std::int64_t step) const {
  std::optional<ArbiterChange> merged_change;
  for (const Entry& e : entries_) {
    const bool applies = e.every_episode ? step == e.step
                                         : (episode == e.episode && step == e.step) ||
                                               (episode > e.episode && step == 0);
    if (!applies)
      continue;
    merged_change = merged(merged_change.value_or(ArbiterChange{}), e.change);
  }
  return merged_change;
}

}  // namespace hydestoc
