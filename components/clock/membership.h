#pragma once

// Who is on a DDS rig, as its clock sees it: the members that announced
// themselves (Hello, each bound to the participant that announced it), the
// roster the clock counts on (one member per role, one per guidance
// source), their StepDone reports, and whom to blame when a step is late.
// The clock (lockstep_clock.h) drives the episodes; this class keeps the
// people. It hears and speaks through a MembershipTransport, DDS on the rig.

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "components/clock/membership_transport.h"

namespace hydestoc {

class Membership {
 public:
  /// `config_digest`: what every member must have loaded; `wind_needed`:
  /// the campaign's wind has parts; `needed_sources`: the guidance sources
  /// its rule flies.
  Membership(MembershipTransport& transport, std::uint64_t config_digest, bool wind_needed,
             std::set<std::string> needed_sources);

  /// From now on, a member announced from another host than `host` (its
  /// Hello's boot id, host_clock.h) is refused by name: what needs one
  /// clock across the rig (the overrun policy hold) asks for it. The
  /// refusal throws (InputError: the clock stops, exit 2) until
  /// host_refusal_stops(false), from when it only refuses the member, so
  /// that a stray process cannot end a running campaign.
  void require_host(std::string host, std::string why) {
    host_ = std::move(host);
    host_why_ = std::move(why);
  }
  void host_refusal_stops(bool stops) { host_refusal_stops_ = stops; }

  /// Takes the announcements and `campaign`'s StepDone reports (a report
  /// under a known member's name from another participant is refused).
  void take(std::uint32_t campaign);
  /// Admits announced members: guidance sources at any step boundary (a
  /// source already served is handed over), the others and returning ones at
  /// an episode boundary; a second member of a role waits. Whether the
  /// roster changed.
  bool admit(bool episode_boundary, std::uint32_t episode);
  /// Whether admit(false, episode) would change the roster now.
  bool admission_pending(std::uint32_t episode) const;
  /// Publishes the roster of `campaign` (its clock started at `started_us`).
  void publish_roster(std::uint32_t campaign, std::uint64_t started_us);

  /// The roles and sources missing to go on (at start-up: also to start).
  std::vector<std::string> missing(bool at_startup) const;
  /// The member holding `role`, if any.
  std::optional<std::string> member_of(const std::string& role) const;
  /// The guidance sources on the roster, by name, and their members.
  const std::map<std::string, std::string>& sources() const { return sources_; }
  /// Whether an announced member, on the roster or not, has `role`.
  bool announced(const std::string& role) const;

  /// Whether `member` has reported `step` of `episode`, or a later one.
  bool done_by(const std::string& member, std::uint32_t episode, std::int64_t step) const;
  /// The roster's members that have not reported `step` of `episode`.
  std::vector<std::string> not_done(std::uint32_t episode, std::int64_t step) const;
  /// Whether the dynamics has reported that `episode` ended, at `step` or
  /// before (it can be steps ahead of the barrier the clock awaits).
  bool episode_over(std::uint32_t episode, std::int64_t step) const;

  /// Drops the late members of a step (after a roll call): the earliest
  /// late stage is blamed; optional members (wind, guidance sources) are
  /// dropped and the step goes on. Returns what is lost for good (a
  /// required member, the last source: a rig fault), or "" to go on;
  /// `wind_lost` is set if the wind went.
  std::string drop_late(std::uint32_t episode, std::int64_t step, std::chrono::milliseconds waited,
                        bool& wind_lost);

  /// Whether `from` speaks for `member` (a name admitted once) from another
  /// participant than the one that announced it; then it is counted as
  /// foreign.
  bool impersonates(const std::optional<bus::ParticipantKey>& from, const std::string& member,
                    const std::string& what);
  /// Whether `member` is a name admitted once (bound to the participant
  /// that announced it).
  bool admitted_once(const std::string& member) const { return bound_.count(member) > 0; }
  /// Samples under members' names from other participants, so far.
  std::int64_t foreign() const { return foreign_; }

 private:
  struct Member {
    std::string role, source;
  };
  struct Done {
    std::uint32_t episode = 0;
    std::int64_t step = -2;
    bool episode_over = false;
  };

  /// What admit() does with announced member `name` now (`on`: the roster).
  /// kOverLimit: a new source while the Tick's kMaxSources are all taken.
  enum class Admission { kNone, kSource, kRole, kSecond, kOverLimit };
  Admission admission(const std::string& name, const Member& m, const std::vector<std::string>& on,
                      bool episode_boundary, std::uint32_t episode) const;
  /// Whether a member serving `source` can be admitted without a Tick
  /// listing more than kMaxSources sources.
  bool fits_the_tick(const std::string& source) const;
  void take_hellos();
  std::vector<std::string> roster() const;

  MembershipTransport& transport_;
  std::uint64_t config_digest_;
  bool wind_needed_;
  std::set<std::string> needed_sources_;

  std::map<std::string, Member> known_;  ///< announced and not gone
  /// Every name admitted to `known_`, and the participant that announced it:
  /// its samples count only from there.
  std::map<std::string, bus::ParticipantKey> bound_;
  std::set<std::string> retired_;         ///< handed over or lost: never re-admitted
  std::set<std::string> refused_;         ///< refused for another configuration
  std::set<std::string> dropped_;         ///< a lost dynamics, sensor or arbiter: may come back
  std::set<std::string> second_members_;  ///< announced for a role that is served (warned once)
  std::set<std::string> impostors_;       ///< names announced by a second participant (warned once)
  std::set<std::string> over_limit_;      ///< sources past the Tick's kMaxSources (warned once)
  std::int64_t foreign_ = 0;  ///< samples under a member's name from another participant
  std::map<std::string, Done> done_;
  // The roster: one member per role, one per guidance source.
  std::map<std::string, std::string> roles_;    ///< role -> member
  std::map<std::string, std::string> sources_;  ///< source -> member
  std::uint32_t roster_version_ = 0;
  std::string host_, host_why_;  ///< require_host()'s; empty: any host
  bool host_refusal_stops_ = true;
};

/// "a, b, c".
std::string joined(const std::vector<std::string>& names);

}  // namespace hydestoc
