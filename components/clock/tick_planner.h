#pragma once

// Which Ticks the lockstep clock sends in an episode, and when (docs/architecture.md,
// "The lockstep protocol"): the go for a step (one Tick, or a Tick from each
// step with a live change), the next steps' Ticks sent ahead while the ones
// before them run, a roll call's Ticks again, and when a paced step is
// released. The clock (lockstep_clock.h) writes what this plans to DDS and
// waits; this class knows no DDS.

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <vector>

#include "components/guidance/arbiter_change.h"

namespace hydestoc {

struct TickPacing {
  double step_s = 0.0;           ///< the simulated time of one step
  double realtime_factor = 0.0;  ///< 0: as fast as possible
  int steps_per_tick = 1;        ///< the steps one Tick is a go for when not paced
  /// The most steps a Tick is a go for after its first (the wire's kMaxMoreSteps).
  std::int64_t max_more_steps = 0;
};

/// One Tick: the go for steps `step` .. `step` + `more_steps`, with the live
/// change the arbiter applies before `step`, if any.
struct PlannedTick {
  std::int64_t step = 0;
  std::uint32_t more_steps = 0;
  std::optional<ArbiterChange> change;
};

/// What keeps the clock from ticking ahead while a step runs.
struct TickAheadBlockers {
  bool episode_over = false;       ///< the dynamics has reported the episode's end
  bool admission_pending = false;  ///< a member waits to join at a step boundary
};

class TickPlanner {
 public:
  using Clock = std::chrono::steady_clock;
  /// The live change scheduled before step `step` of the episode flown, if
  /// any; asked each time a step is ticked (the schedule grows meanwhile).
  using ScheduledChange = std::function<std::optional<ArbiterChange>(std::int64_t step)>;

  TickPlanner(TickPacing pacing, ScheduledChange scheduled_change);

  /// A new episode: nothing is ticked.
  void start_episode();
  /// Paced steps are released from `start` on (the episode's step -1
  /// barrier, so that no episode opens late).
  void release_from(Clock::time_point start);

  /// When step `step` is released: `start` + step * step_s / realtime_factor
  /// when paced; nullopt when not (a step goes once the one before is done).
  std::optional<Clock::time_point> release_time(std::int64_t step) const;
  /// Whether `step` awaits its go: no Tick sent so far reaches it.
  bool awaits_go(std::int64_t step) const { return next_step_ <= step; }

  /// The go for `step`, if it awaits one: its steps are then ticked (one,
  /// or steps_per_tick when not paced).
  std::vector<PlannedTick> tick(std::int64_t step);
  /// The next steps' Ticks, sent while `step` runs, if nothing keeps them
  /// back; they are then ticked.
  std::vector<PlannedTick> tick_ahead(std::int64_t step, TickAheadBlockers blockers);
  /// The Ticks again for `step` .. the last step ticked (a roll call), each
  /// with the change it was ticked with.
  std::vector<PlannedTick> retick(std::int64_t step) const;

  /// The live change the arbiter applies before `step`, if any: the one it
  /// was ticked with, or the schedule's for a step not ticked yet.
  std::optional<ArbiterChange> change_at(std::int64_t step) const;
  /// The first step not ticked yet: where an operator's change can still go.
  std::int64_t next_step() const { return next_step_; }

 private:
  bool paced() const { return pacing_.realtime_factor > 0.0; }
  std::int64_t steps_per_tick() const { return paced() ? 1 : pacing_.steps_per_tick; }
  /// Ticks steps first .. last: their Ticks, taken as sent.
  std::vector<PlannedTick> tick_steps(std::int64_t first, std::int64_t last);
  /// Steps first .. last as Ticks: a new one from each step with a live
  /// change, and after max_more_steps more.
  std::vector<PlannedTick> split(std::int64_t first, std::int64_t last) const;

  TickPacing pacing_;
  ScheduledChange scheduled_change_;
  Clock::time_point start_;
  std::int64_t next_step_ = 0;
  std::map<std::int64_t, ArbiterChange> sent_changes_;  ///< by the step they apply before
};

}  // namespace hydestoc
