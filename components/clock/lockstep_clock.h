#pragma once

// The clock and campaign runner of the DDS rig (docs/architecture.md, "The lockstep protocol",
// "Membership, faults, live swap", "Monte Carlo").
//
// It waits for the members the campaign needs (naming the missing ones at
// the start-up deadline), then runs each episode: EpisodeStart, every
// member's StepDone(-1), and the steps: one Tick, sent ahead, is the go
// for several, and the dynamics' StepDone at the last of them stands for
// every member and step (its input is the end of each step's chain). If it
// misses the step deadline, a roll call (a Tick again) asks every member
// for its StepDone of each step ticked, and a member whose StepDone then
// misses the deadline is lost: an optional one (a guidance source, wind)
// is dropped and the step's barrier re-run with the smaller roster (the
// arbiter falls back); a required one (dynamics, sensor, arbiter), or the
// last guidance source, aborts the episode as a rig fault, and the
// campaign goes on if a replacement joins within the rejoin time (the lost
// member itself, come back from a freeze, counts), or stops naming it. One
// member per role: a second one is not admitted (and acts on nothing). New
// members are admitted at step boundaries; one serving a source already on
// the roster takes it over and the old one retires. Operator requests
// (hydestoc-ctl) are answered and scheduled (operator_desk.h). Who is on
// the rig, and whom a late step blames, is membership.h's. Results are
// written exactly as the local rig writes them.
//
// Paced, a step whose chain completes after its release plus the budget is
// an overrun, and the overrun policy says what a late step does
// (docs/real-time.md): under wait the plant waits (the lockstep; the local
// rig's bytes); under hold each Tick carries the time, three quarters of the
// budget after the release, at which the arbiter flies the step without the
// guidance commands that have not come (as if never sent: it falls back),
// so that the dynamics steps on time. Each such drop (episode, step,
// source) is written to drops.csv, and hydestoc-mc --drops flies the same
// campaign without them: the same bytes. A late sensor, wind or dynamics is
// an overrun as under wait. Hold compares CLOCK_MONOTONIC times across the
// rig's processes, so it refuses a member on another host.

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "components/bus/node_runtime.h"
#include "components/bus/topic_traits.h"
#include "components/campaign/campaign.h"
#include "components/campaign/drops_csv.h"
#include "components/campaign/latency_histogram.h"
#include "components/campaign/results.h"
#include "components/campaign/step_timing.h"
#include "components/clock/change_schedule.h"
#include "components/clock/execution_collector.h"
#include "components/clock/membership.h"
#include "components/clock/operator_desk.h"
#include "components/clock/tick_planner.h"

namespace hydestoc {

/// What a paced step late past its budget does (see above).
enum class OverrunPolicy { kWait, kHold };

struct ClockTiming {
  std::chrono::milliseconds startup_timeout{20000};
  std::chrono::milliseconds step_deadline{5000};
  std::chrono::milliseconds rejoin_timeout{3000};
  double realtime_factor = 0.0;  ///< 0: as fast as possible
  /// The steps one Tick is a go for (1 when paced): fewer samples per step.
  int steps_per_tick = 8;
  /// Paced: the time a step's chain may take from its release (0: the slot,
  /// dt / realtime_factor); a step complete later is an overrun.
  std::chrono::microseconds budget{0};
  /// Paced: also write each step's timing (step_timing.csv).
  bool step_timing_rows = false;
  OverrunPolicy overrun = OverrunPolicy::kWait;
};

class LockstepClock {
 public:
  LockstepClock(bus::NodeRuntime& node, CampaignOptions options, ClockTiming timing);
  /// Runs the campaign; returns the exit status (0: complete).
  int run();

 private:
  using Clock = std::chrono::steady_clock;

  void drain();
  /// Waits, draining, until `ready()` or `deadline`; false at the deadline
  /// or on a stop signal.
  bool wait_until(const std::function<bool()>& ready, Clock::time_point deadline);
  /// Admits what can be admitted now and publishes the roster if it changed.
  void admit(bool episode_boundary);
  void publish_roster();
  /// Why a live change is refused ("" if it is not).
  std::string refusal(const ArbiterChange& change) const;
  /// Writes the Tick (the Ticks, in order); on a roll call every member
  /// reports its StepDone.
  /// `hold_at_us`: the Tick's hold time (0: the arbiter waits).
  void publish_tick(const PlannedTick& tick, std::uint32_t attempt, bool roll_call,
                    std::int64_t hold_at_us = 0);
  void publish_ticks(const std::vector<PlannedTick>& ticks, std::uint32_t attempt, bool roll_call,
                     std::int64_t hold_at_us = 0);
  /// Hold: takes the arbiter's commands of this episode, and the drops they name.
  void take_actuator_commands();
  /// Hold: waits (to the step deadline at most) for the arbiter's commands
  /// of the episode's `steps` steps, so that its drops are all known.
  void await_actuator_commands(std::int64_t steps);
  /// Ticks what may be ticked while `step` is awaited (tick_planner.h),
  /// waiting for its release time when paced.
  void tick_through(std::int64_t step);
  /// Step `step`'s barrier is passed: its latency is recorded.
  void note_barrier(std::int64_t step);
  /// Records the change flown from `step` on, once the step is reached.
  void note_change(std::int64_t step);
  /// Runs one episode; returns its result, or nullopt if the rig cannot go on.
  std::optional<EpisodeRow> run_episode(std::uint64_t index);
  EpisodeRow rig_fault_row(std::uint64_t index, std::int64_t step, const std::string& why) const;
  CampaignColumns flown_row_columns() const;
  bool await_replacement(const std::string& role);
  void report_rate(Clock::duration elapsed);
  /// The progress line's account: landings, and overruns and drops where counted.
  std::string progress_text(std::uint64_t landed) const;
  /// Paced: the clock's own work for `step` (own_work_), into the account.
  void note_own_work(std::int64_t step);
  /// Paced: waits (bounded) for the members' last execution times.
  void await_execution_times();

  bus::NodeRuntime& node_;
  CampaignOptions options_;
  RigSetup setup_;
  ClockTiming timing_;
  std::string wind_name_;
  std::uint32_t campaign_ = 0;
  std::uint64_t started_us_ = 0;  ///< system clock, for the one-clock-per-rig rule
  std::uint32_t episode_ = 0;
  /// What flies this episode: the settings at its step 0 and the later
  /// changes sent, as its row records them (results.h).
  ArbiterSettings flown_;
  std::string changes_;
  ChangeSchedule schedule_;

  std::optional<DdsMembershipTransport> membership_transport_;
  std::optional<Membership> members_;
  OperatorDesk desk_;
  bus::Writer<hydestoc_msg_EpisodeStart> start_writer_;
  bus::Writer<hydestoc_msg_Tick> tick_writer_;
  bus::Reader<hydestoc_msg_EpisodeResult> result_reader_;
  /// Rosters of other participants: another campaign's on this rig is a
  /// second clock; the one that started later stops.
  bus::Reader<hydestoc_msg_Roster> rival_roster_reader_;

  bool wind_lost_ = false;
  std::optional<hydestoc_msg_EpisodeResult> result_;
  TickPlanner planner_;                    ///< this episode's Ticks, and the changes they carry
  LatencyHistogram step_latency_;          ///< the time each step took, barrier to barrier
  std::optional<StepTiming> step_timing_;  ///< paced campaigns': release and completion
  struct Barrier {
    std::int64_t step = -1;
    Clock::time_point at;
  };
  Barrier last_barrier_;  ///< the last barrier whose steps' latency is recorded
  /// Hold: the arbiter's commands (drops.csv's source), the steps of this
  /// episode they came for, and the drops of the campaign so far.
  std::optional<bus::Reader<hydestoc_msg_ActuatorCommand>> actuator_reader_;
  std::set<std::int64_t> commanded_steps_;
  DroppedCommands drops_;
  std::uint64_t drop_count_ = 0;
  /// Paced: the members' execution times, and the clock's own work per
  /// step: from its wake at the step's release to the Tick written, plus
  /// from the wake that took the step's barrier to its account done.
  std::optional<ExecutionCollector> execution_;
  struct OwnWork {
    Clock::time_point woke;     ///< the last wake, at a release or draining the bus
    Clock::duration release{};  ///< this step's release's share
  };
  OwnWork own_work_;
};

}  // namespace hydestoc
