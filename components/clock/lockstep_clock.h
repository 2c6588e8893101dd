#pragma once

// The clock and campaign runner of the DDS rig (DESIGN.md "Lockstep",
// "Membership, faults, live swap", "Monte Carlo").
//
// It waits for the members the campaign needs (naming the missing ones at
// the start-up deadline), then runs each episode: EpisodeStart, every
// member's StepDone(-1), and for each step k a Tick(k) and the dynamics'
// StepDone(k), which stands for all (its input is the end of the step's
// chain). If that misses the step deadline, a roll call (the Tick again)
// asks every member for its StepDone(k), and a member whose StepDone then
// misses the deadline is lost: an optional one (a guidance source, wind) is dropped and the step's
// barrier re-run with the smaller roster (the arbiter falls back); a
// required one (dynamics, sensor, arbiter), or the last guidance source,
// aborts the episode as a rig fault, and the campaign goes on if a
// replacement joins within the rejoin time (the lost member itself, come
// back from a freeze, counts), or stops naming it. One member per role: a
// second one is not admitted (and acts on nothing). New members
// are admitted at step boundaries; one serving a source already on the
// roster takes it over and the old one retires. Operator requests
// (hydestoc-ctl) are answered and scheduled. Results are written exactly as
// the local rig writes them.

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "components/bus/node_runtime.h"
#include "components/bus/topic_traits.h"
#include "components/clock/change_schedule.h"
#include "components/clock/latency_histogram.h"
#include "components/rig/campaign.h"
#include "components/rig/results.h"

namespace hydestoc {

struct ClockTiming {
  std::chrono::milliseconds startup_timeout{20000};
  std::chrono::milliseconds step_deadline{5000};
  std::chrono::milliseconds rejoin_timeout{3000};
  double realtime_factor = 0.0;  ///< 0: as fast as possible
};

class LockstepClock {
 public:
  LockstepClock(bus::NodeRuntime& node, CampaignOptions options, ClockTiming timing);
  /// Runs the campaign; returns the exit status (0: complete).
  int run();

 private:
  struct Member {
    std::string role, source;
    /// The participant that announced it: its samples count only from there.
    std::optional<bus::ParticipantKey> participant;
  };
  struct Done {
    std::uint32_t campaign = 0, episode = 0;
    std::int64_t step = -2;
    bool episode_over = false;
  };
  using Clock = std::chrono::steady_clock;

  void drain();
  /// Takes the members' announcements (Hello).
  void take_hellos();
  /// Whether `writer` speaks for the known `member` from another
  /// participant than the one that announced it.
  template <typename T>
  bool impersonates(const bus::Reader<T>& reader, dds_instance_handle_t writer,
                    const std::string& member);
  /// Warns once of samples under a member's name from another process.
  void count_foreign(const std::string& what, const std::string& member);
  /// Waits, draining, until `ready()` or `deadline`; false at the deadline
  /// or on a stop signal.
  bool wait_until(const std::function<bool()>& ready, Clock::time_point deadline);
  std::vector<std::string> roster() const;
  void publish_roster();
  std::vector<std::string> missing_roles(bool at_startup = false) const;
  bool episode_over() const;
  void admit(bool episode_boundary, bool publish = true);
  bool done_by(const std::string& member, std::int64_t step) const;
  std::vector<std::string> not_done(std::int64_t step) const;
  /// Why a live change is refused ("" if it is not).
  std::string refusal(const ArbiterChange& change) const;
  void handle_controls();
  /// Tick(step); on a roll call every member reports its StepDone.
  void publish_tick(std::int64_t step, std::uint32_t attempt, bool roll_call);
  /// Runs one episode; returns its result, or nullopt if the rig cannot go on.
  std::optional<EpisodeRow> run_episode(std::uint64_t index);
  EpisodeRow rig_fault_row(std::uint64_t index, std::int64_t step, const std::string& why) const;
  CampaignColumns flown_row_columns() const;
  bool drop_lost(std::int64_t step, std::chrono::milliseconds waited, std::string& fault);
  bool await_replacement(const std::string& role);
  void report_rate(Clock::duration elapsed);

  bus::NodeRuntime& node_;
  CampaignOptions options_;
  RigSetup setup_;
  ClockTiming timing_;
  std::string wind_name_;
  bool wind_needed_ = false;
  std::uint32_t campaign_ = 0;
  std::uint64_t started_us_ = 0;  ///< system clock, for the one-clock-per-rig rule
  std::uint32_t episode_ = 0;
  /// What flies this episode: the settings at its step 0 and the later
  /// changes sent, as its row records them (results.h).
  ArbiterSettings flown_;
  std::string changes_;
  ChangeSchedule schedule_;

  bus::Writer<hydestoc_msg_Roster> roster_writer_;
  bus::Writer<hydestoc_msg_EpisodeStart> start_writer_;
  bus::Writer<hydestoc_msg_Tick> tick_writer_;
  bus::Writer<hydestoc_msg_ControlAck> ack_writer_;
  bus::Reader<hydestoc_msg_Hello> hello_reader_;
  bus::Reader<hydestoc_msg_StepDone> done_reader_;
  bus::Reader<hydestoc_msg_EpisodeResult> result_reader_;
  bus::Reader<hydestoc_msg_Control> control_reader_;
  /// Rosters of other participants: another campaign's on this rig is a
  /// second clock; the one that started later stops.
  bus::Reader<hydestoc_msg_Roster> rival_roster_reader_;

  std::map<std::string, Member> known_;   ///< announced and not gone
  std::set<std::string> retired_;         ///< handed over or lost: never re-admitted
  std::set<std::string> refused_;         ///< refused for another configuration
  std::set<std::string> dropped_;         ///< a lost dynamics, sensor or arbiter: may come back
  std::set<std::string> second_members_;  ///< announced for a role that is served (warned once)
  std::set<std::string> impostors_;       ///< names announced by a second participant (warned once)
  std::int64_t foreign_ = 0;  ///< samples under a member's name from another participant
  std::uint64_t config_digest_ = 0;
  std::map<std::uint64_t, hydestoc_msg_ControlAck> answered_;  ///< by request id
  bool wind_lost_ = false;
  std::map<std::string, Done> done_;
  std::optional<hydestoc_msg_EpisodeResult> result_;
  // The roster: one member per role, one per guidance source.
  std::map<std::string, std::string> roles_;    ///< role -> member
  std::map<std::string, std::string> sources_;  ///< source -> member
  std::uint32_t roster_version_ = 0;
  std::int64_t next_step_ = 0;
  LatencyHistogram step_latency_;  ///< tick to barrier, each step
};

}  // namespace hydestoc
