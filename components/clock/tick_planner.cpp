#include "components/clock/tick_planner.h"

#include <stdexcept>
#include <utility>

namespace hydestoc {

TickPlanner::TickPlanner(TickPacing pacing, ScheduledChange scheduled_change)
    : pacing_(pacing), scheduled_change_(std::move(scheduled_change)) {
  // Else a go would tick no step, and the step would wait for ever.
  if (pacing_.steps_per_tick < 1)
    throw std::invalid_argument("steps_per_tick: a Tick is the go for one step at least");
}

void TickPlanner::start_episode() {
  next_step_ = 0;
  sent_changes_.clear();
}

void TickPlanner::release_from(Clock::time_point start) {
  start_ = start;
}

std::optional<TickPlanner::Clock::time_point> TickPlanner::release_time(std::int64_t step) const {
  if (!paced())
    return std::nullopt;
  return start_ + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                      static_cast<double>(step) * pacing_.step_s / pacing_.realtime_factor));
}

std::vector<PlannedTick> TickPlanner::tick(std::int64_t step) {
  if (!awaits_go(step))
    return {};
  return tick_steps(step, step + steps_per_tick() - 1);
}

std::vector<PlannedTick> TickPlanner::tick_ahead(std::int64_t step, TickAheadBlockers blockers) {
  // The next steps' Tick goes out while the steps ticked before them run:
  // the dynamics reports only each Tick's last step, and holds the next
  // Tick by then, so each step starts on the dynamics' state rather than on
  // a Tick from the clock (one hop less per step); one Tick and one StepDone
  // for several steps are fewer samples. Not while a member waits to join
  // (it joins at a boundary with nothing ticked ahead, so that no member
  // leaves a ticked step undone), nor past the end, nor when paced (each
  // step waits for its release time), nor more than one Tick's steps ahead.
  const std::int64_t per_tick = steps_per_tick();
  if (paced() || next_step_ > step + per_tick || blockers.episode_over ||
      blockers.admission_pending)
    return {};
  return tick_steps(next_step_, next_step_ + per_tick - 1);
}

std::vector<PlannedTick> TickPlanner::retick(std::int64_t step) const {
  return split(step, next_step_ - 1);
}

std::optional<ArbiterChange> TickPlanner::change_at(std::int64_t step) const {
  // A step ticked keeps the change it was ticked with: the schedule may
  // gain one for it (an operator's) before it is flown.
  if (step < next_step_) {
    const auto sent = sent_changes_.find(step);
    return sent == sent_changes_.end() ? std::nullopt : std::optional(sent->second);
  }
  return scheduled_change_(step);
}

std::vector<PlannedTick> TickPlanner::tick_steps(std::int64_t first, std::int64_t last) {
  std::vector<PlannedTick> ticks = split(first, last);
  for (const PlannedTick& t : ticks) {
    if (t.change)
      sent_changes_[t.step] = *t.change;
  }
  next_step_ = last + 1;
  return ticks;
}

std::vector<PlannedTick> TickPlanner::split(std::int64_t first, std::int64_t last) const {
  // A live change goes with the Tick whose first step it applies before.
  std::vector<PlannedTick> ticks;
  std::int64_t from = first;
  for (std::int64_t step = first + 1; step <= last + 1; ++step) {
    if (step > last || change_at(step) || step - from > pacing_.max_more_steps) {
      ticks.push_back({from, static_cast<std::uint32_t>(step - 1 - from), change_at(from)});
      from = step;
    }
  }
  return ticks;
}

}  // namespace hydestoc
