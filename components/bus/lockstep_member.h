#pragma once

// The part of the lockstep protocol every member shares, in one place so
// that no node forgets a piece of it (docs/architecture.md, "The lockstep protocol"):
//   announce (Hello) -> for each EpisodeStart: reset, report StepDone(-1)
//   -> for each step k a Tick is the go for, in step order: once the
//   node's inputs for step k are there, run the step, publish its outputs,
//   and, for the dynamics at a Tick's last step or on a roll call, report
//   StepDone(k) -> goodbye on stop. The dynamics' StepDone(k) stands for
//   every member's and every earlier step's: its input is the end of the
//   step's chain. One Tick is the go for several steps, and the clock ticks
//   ahead, so a member may hold the go for steps after the one it is doing;
//   nothing past the step in which a member's episode ended is done.
// A Tick for a step already done (a re-run of the barrier after the roster
// changed) only repeats StepDone: no step is computed twice, so random
// streams stay where the local rig has them. A guidance source that joined
// mid-episode (a swap) starts at the first Tick that lists it. A member the
// roster no longer lists (it was replaced) retires; a dynamics, sensor, wind
// or arbiter acts only while the roster lists it, and one dropped from it
// (late: frozen) announces itself again to be readmitted at an episode
// start. A member stays with the
// campaign it is in while that campaign's clock runs: another clock's
// EpisodeStart waits until the first clock has gone, and its rosters neither
// readmit nor retire the member (they only say whether it is on them), so a
// second clock on a rig never takes members from the first.
// Samples are handled as they arrive, in the receiving thread
// (listener_delivery.h); nothing sleeps. Each step's own execution time
// (the call of the step that completed it, outputs written) goes to the
// clock in batches (execution_batch.h).

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include "components/bus/dds.h"
#include "components/bus/execution_batch.h"
#include "components/bus/roster_senders.h"
#include "components/bus/stop_signal.h"
#include "components/bus/topic_traits.h"

namespace hydestoc::bus {

struct MemberIdentity {
  std::string role;    ///< dynamics, sensor, wind, guidance, arbiter
  std::string source;  ///< guidance: the source it serves
};

/// What a node's step function says.
enum class StepStatus { kWaiting, kDone, kEpisodeOver };

class LockstepMember {
 public:
  struct Handlers {
    /// Takes the node's own input readers (called on every wake-up);
    /// `acting` is false while the member is not on its roster (a second
    /// member of a role, or one dropped), when inputs are not its to judge.
    std::function<void(bool acting)> drain;
    /// A new episode: reset the logic, publish any initial output.
    std::function<void(const hydestoc_msg_EpisodeStart&)> reset;
    /// Step k if its inputs are there; kWaiting otherwise. `senders` are
    /// the participants this campaign's roster lists: take each input only
    /// from its sender's (StepCache::find).
    std::function<StepStatus(const hydestoc_msg_Tick&, const RosterSenders& senders)> step;
    /// How many inputs came from another participant than their sender's
    /// so far (the node's StepCache::foreign()); reported at episode starts.
    std::function<std::int64_t()> foreign;
    /// Optional: when the step the node waits for is to be tried again
    /// though no sample came (the arbiter's hold: lockstep_clock.h); none:
    /// only when one comes.
    std::function<std::optional<std::chrono::steady_clock::time_point>()> wake_at;
  };

  /// `waitset` must have the node's input readers attached; `config_digest`
  /// (config_digest() of node_setup.h) lets the clock refuse a member that
  /// loaded other configuration files than it did.
  LockstepMember(const Participant& participant, WaitSet& waitset, MemberIdentity identity,
                 std::uint64_t config_digest, Handlers handlers);
  /// Runs until a stop signal, or retirement. Returns the exit status.
  int run(const StopSignal& stop);
  const std::string& name() const { return name_; }

 private:
  void report_done(std::int64_t step, std::uint32_t attempt, bool episode_over);
  /// Whether this member reports its StepDone for the step of `tick` (a
  /// step's copy of its Tick, more_steps the steps left in it): the
  /// dynamics at a Tick's last step and where the episode ended (`episode_over`);
  /// every member on a roll call.
  bool reports(const hydestoc_msg_Tick& tick, bool episode_over) const;
  /// Warns of inputs refused as foreign since the last report.
  void report_foreign();
  /// Whether `tick` lists this member as the guidance source it serves.
  bool lists_me(const hydestoc_msg_Tick& tick) const;
  /// Takes the go for one step (`tick.step`): kept while the step is to
  /// come, answered with StepDone again where it is done and reported.
  void take_tick(const hydestoc_msg_Tick& tick);
  void say_hello(bool leaving);
  void on_wake();
  /// Runs the ticked steps in order while their inputs are there.
  void run_ticked_steps();
  /// How long run() may wait for a sample: a second at most, less where
  /// the node asked to be woken sooner.
  std::chrono::nanoseconds time_to_wait() const;
  void begin_episode(const hydestoc_msg_EpisodeStart& start, dds_instance_handle_t clock);
  /// Whether a sample of `campaign` must wait: this member is in another
  /// campaign whose clock still runs.
  bool held_by_other_clock(std::uint32_t campaign) const;
  /// A dynamics, sensor, wind or arbiter acts only while the roster of its
  /// campaign lists it (one per role: a second one waits, never mixes in);
  /// a guidance source resets before it is admitted (a swap), and the
  /// arbiter takes only the listed member's commands.
  bool may_act() const;
  bool on_roster_of(std::uint32_t campaign) const;
  bool may_begin(std::uint32_t campaign) const;
  /// Whether a clock topic's sample of `campaign` from `writer`'s
  /// participant comes from that campaign's clock (the participant of the
  /// first roster seen for it); none while no roster of it has come.
  template <typename T>
  std::optional<bool> from_clock(std::uint32_t campaign, const Reader<T>& reader,
                                 dds_instance_handle_t writer) const;
  /// Whether `roster` lists this member with another participant than its own.
  bool misstates_me(const hydestoc_msg_Roster& roster) const;

  const Participant& participant_;
  WaitSet& waitset_;
  MemberIdentity identity_;
  Handlers handlers_;
  std::uint64_t config_digest_;
  std::string name_;
  std::string own_participant_;  ///< this process's participant, as a roster gives it
  Writer<hydestoc_msg_Hello> hello_;
  Writer<hydestoc_msg_StepDone> done_;
  Reader<hydestoc_msg_EpisodeStart> starts_;
  Reader<hydestoc_msg_Tick> ticks_;
  Reader<hydestoc_msg_Roster> rosters_;
  ExecutionBatch execution_;

  std::optional<hydestoc_msg_EpisodeStart> episode_;               ///< the current one
  dds_instance_handle_t clock_ = 0;                                ///< the writer of episode_
  std::optional<Taken<hydestoc_msg_EpisodeStart>> waiting_start_;  ///< another clock's
  std::int64_t last_done_ = -1;
  bool last_over_ = false;
  /// The go for each step not yet done, by step: the clock ticks ahead.
  std::map<std::int64_t, hydestoc_msg_Tick> ahead_;
  /// This member's place on a campaign's roster.
  struct RosterPlace {
    dds_instance_handle_t clock = 0;                  ///< the roster's writer
    bool listed = false;                              ///< has appeared on it
    bool on = false;                                  ///< on its latest version
    RosterSenders senders;                            ///< of its latest version
    std::optional<ParticipantKey> clock_participant;  ///< its first roster's writer's
  };
  std::map<std::uint32_t, RosterPlace> places_;  ///< by campaign, of live clocks
  std::atomic<bool> retired_{false};             ///< set where samples are handled, read by run()
  /// handlers_.wake_at(), steady-clock ticks (0: none): set where samples
  /// are handled, waited for by run().
  std::atomic<std::int64_t> wake_at_{0};
  std::int64_t foreign_reported_ = 0;
  std::int64_t foreign_clock_ = 0;  ///< rosters, starts and ticks from another participant
};

}  // namespace hydestoc::bus
