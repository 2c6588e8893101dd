#include "components/bus/lockstep_member.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>

#include "components/bus/convert.h"
#include "components/bus/host_clock.h"
#include "components/bus/listener_delivery.h"
#include "components/bus/roles.h"
#include "components/bus/wire_counts.h"

namespace hydestoc::bus {

LockstepMember::LockstepMember(const Participant& participant, WaitSet& waitset,
                               MemberIdentity identity, std::uint64_t config_digest,
                               Handlers handlers)
    : participant_(participant),
      waitset_(waitset),
      identity_(std::move(identity)),
      handlers_(std::move(handlers)),
      config_digest_(config_digest),
      name_(fmt::format("{}-{}", identity_.source.empty() ? identity_.role : identity_.source,
                        ::getpid())),
      own_participant_(participant_text(participant.key())),
      hello_(participant),
      done_(participant),
      starts_(participant),
      ticks_(participant),
      rosters_(participant),
      execution_(participant, name_, identity_.role, identity_.source) {
  waitset_.attach(starts_.condition());
  waitset_.attach(ticks_.condition());
  waitset_.attach(rosters_.condition());
}

void LockstepMember::say_hello(bool leaving) {
  hydestoc_msg_Hello hello{};
  hello.rig = participant_.rig();
  copy_text(hello.member, name_);
  copy_text(hello.role, identity_.role);
  copy_text(hello.source, identity_.source);
  hello.config_digest = config_digest_;
  copy_text(hello.host, host_id());
  hello.leaving = leaving;
  hello_.write(hello);
}

void LockstepMember::report_done(std::int64_t step, std::uint32_t attempt, bool episode_over) {
  hydestoc_msg_StepDone done{};
  done.rig = participant_.rig();
  done.campaign = episode_->campaign;
  done.episode = episode_->episode;
  done.step = step;
  done.attempt = attempt;
  copy_text(done.member, name_);
  done.episode_over = episode_over;
  done_.write(done);
}

bool LockstepMember::reports(const hydestoc_msg_Tick& tick, bool episode_over) const {
  return tick.roll_call ||
         (identity_.role == kDynamicsRole && (tick.more_steps == 0 || episode_over));
}

bool LockstepMember::held_by_other_clock(std::uint32_t campaign) const {
  return episode_ && episode_->campaign != campaign && starts_.writer_alive(clock_);
}

bool LockstepMember::on_roster_of(std::uint32_t campaign) const {
  const auto place = places_.find(campaign);
  return place != places_.end() && place->second.on;
}

bool LockstepMember::may_act() const {
  return identity_.role == kGuidanceRole || (episode_ && on_roster_of(episode_->campaign));
}

bool LockstepMember::may_begin(std::uint32_t campaign) const {
  return !held_by_other_clock(campaign) &&
         (identity_.role == kGuidanceRole || on_roster_of(campaign));
}

template <typename T>
std::optional<bool> LockstepMember::from_clock(std::uint32_t campaign, const Reader<T>& reader,
                                               dds_instance_handle_t writer) const {
  const auto place = places_.find(campaign);
  if (place == places_.end() || !place->second.clock_participant)
    return std::nullopt;
  return reader.writer_participant(writer) == place->second.clock_participant;
}

void LockstepMember::report_foreign() {
  const std::int64_t foreign = (handlers_.foreign ? handlers_.foreign() : 0) + foreign_clock_;
  if (foreign == foreign_reported_)
    return;
  spdlog::warn(
      "{}: refused {} input sample(s) from a participant that is not their sender on the roster "
      "({} so far): another process writes under a member's name or role, or as the clock",
      name_, foreign - foreign_reported_, foreign);
  foreign_reported_ = foreign;
}

void LockstepMember::begin_episode(const hydestoc_msg_EpisodeStart& start,
                                   dds_instance_handle_t clock) {
  execution_.send_all();  // the last episode's, before this one's StepDone(-1)
  report_foreign();
  episode_ = start;
  clock_ = clock;
  last_done_ = -1;
  last_over_ = false;
  ahead_.clear();
  handlers_.reset(start);
  report_done(-1, 0, false);
}

bool LockstepMember::misstates_me(const hydestoc_msg_Roster& roster) const {
  for (std::uint32_t i = 0; i < member_count(roster); ++i) {
    if (name_ == roster.members[i] && own_participant_ != roster.participants[i])
      return true;
  }
  return false;
}

bool LockstepMember::lists_me(const hydestoc_msg_Tick& tick) const {
  for (std::uint32_t i = 0; i < source_count(tick); ++i) {
    if (name_ == tick.source_members[i])
      return true;
  }
  return false;
}

void LockstepMember::take_tick(const hydestoc_msg_Tick& tick) {
  if (tick.step <= last_done_) {
    const bool over = last_over_ && tick.step == last_done_;
    if (reports(tick, over))
      report_done(tick.step, tick.attempt, over);
  } else if (!last_over_) {
    // A step to come (a later attempt replaces an earlier one); for a
    // member that joined mid-episode (a swap), the first is the step it
    // starts at.
    ahead_[tick.step] = tick;
  }
}

void LockstepMember::on_wake() {
  execution_.send_if_idle();
  handlers_.drain(may_act());
  for (const auto& r : rosters_.take_all()) {
    if (!r.valid || r.sample.rig != participant_.rig())
      continue;
    // A campaign's rosters, episode starts and ticks come from the
    // participant that sent its first roster: its clock. A roster that
    // lists this member speaking from another participant than its own was
    // not written by the clock that admitted it (which lists the
    // participant of its Hello): it is never taken, nor its writer for the
    // clock, even when it comes first.
    if (from_clock(r.sample.campaign, rosters_, r.writer) == false || misstates_me(r.sample)) {
      ++foreign_clock_;
      continue;
    }
    // Rosters of clocks that have gone are forgotten; of two clocks started
    // at once, each campaign's roster history is its own.
    std::erase_if(places_, [&](const auto& entry) {
      return entry.first != r.sample.campaign && !rosters_.writer_alive(entry.second.clock);
    });
    RosterPlace& place = places_[r.sample.campaign];
    place.clock = r.writer;
    if (!place.clock_participant)
      place.clock_participant = rosters_.writer_participant(r.writer);
    place.senders.update(r.sample);
    bool on = false;
    for (std::uint32_t i = 0; i < member_count(r.sample); ++i) {
      on = on || name_ == r.sample.members[i];
    }
    // Another clock's roster is kept too (its episode start waits until
    // this member's clock has gone, and needs to know this member is on
    // it), but only this member's own campaign readmits or retires it.
    const bool own = !held_by_other_clock(r.sample.campaign);
    if (own && on && !place.on && place.listed)
      spdlog::info("{}: back on rig {}'s roster", name_, participant_.rig());
    if (own && !on && place.on && identity_.role != kGuidanceRole) {
      // Dropped (it was late: frozen, or starved): announce again, so that
      // the clock can readmit it at the next episode start.
      spdlog::warn("{}: dropped from rig {}'s roster; announcing again", name_, participant_.rig());
      say_hello(false);
    }
    place.listed = place.listed || on;
    place.on = on;
    // Only a guidance source is ever handed to another process (a swap).
    if (own && place.listed && !on && identity_.role == kGuidanceRole)
      retired_ = true;
  }
  if (waiting_start_) {
    const std::optional<bool> clock =
        from_clock(waiting_start_->sample.campaign, starts_, waiting_start_->writer);
    if (!starts_.writer_alive(waiting_start_->writer)) {
      waiting_start_.reset();  // its clock has gone too
    } else if (clock == false) {
      ++foreign_clock_;
      waiting_start_.reset();
    } else if (clock && may_begin(waiting_start_->sample.campaign)) {
      begin_episode(waiting_start_->sample, waiting_start_->writer);
      waiting_start_.reset();
    }
  }
  for (const auto& s : starts_.take_all()) {
    if (!s.valid || s.sample.rig != participant_.rig())
      continue;
    const std::optional<bool> clock = from_clock(s.sample.campaign, starts_, s.writer);
    if (clock == false) {
      ++foreign_clock_;
      continue;
    }
    // Before its campaign's first roster it waits, to be judged when that comes.
    if (clock && may_begin(s.sample.campaign)) {
      begin_episode(s.sample, s.writer);
      continue;
    }
    if (!held_by_other_clock(s.sample.campaign)) {
      if (!waiting_start_)
        spdlog::info("{}: not on rig {}'s roster: waiting to be admitted", name_,
                     participant_.rig());
    } else if (!waiting_start_ || waiting_start_->sample.campaign != s.sample.campaign) {
      spdlog::warn(
          "{}: campaign {:08x} waits: this member is in campaign {:08x}, whose clock still runs "
          "rig {} (one clock per rig)",
          name_, s.sample.campaign, episode_->campaign, participant_.rig());
    }
    waiting_start_ = s;
  }
  for (const auto& t : ticks_.take_all()) {
    if (!t.valid || t.sample.rig != participant_.rig() || !episode_ ||
        t.sample.campaign != episode_->campaign || t.sample.episode != episode_->episode ||
        !may_act()) {
      continue;
    }
    if (from_clock(t.sample.campaign, ticks_, t.writer) != true) {
      ++foreign_clock_;
      continue;
    }
    // A late joiner also gets the last Ticks sent (they are kept for it): a
    // guidance source swapped in starts at the first that lists it, not at
    // steps of the process it takes over from.
    if (identity_.role == kGuidanceRole && !lists_me(t.sample))
      continue;
    if (t.sample.more_steps > hydestoc_msg_kMaxMoreSteps) {
      spdlog::warn("{}: refused a Tick for {} more steps (at most {})", name_, t.sample.more_steps,
                   hydestoc_msg_kMaxMoreSteps);
      continue;
    }
    // One Tick is the go for each of its steps; its change applies before
    // the first. Each step's copy keeps the steps left in its Tick.
    hydestoc_msg_Tick tick = t.sample;
    const std::int64_t last = t.sample.step + t.sample.more_steps;
    for (std::int64_t step = t.sample.step; step <= last; ++step) {
      tick.step = step;
      tick.more_steps = static_cast<std::uint32_t>(last - step);
      tick.has_change = tick.has_change && step == t.sample.step;
      take_tick(tick);
    }
  }
  run_ticked_steps();
  if (handlers_.wake_at) {
    const std::optional<std::chrono::steady_clock::time_point> at = handlers_.wake_at();
    const std::int64_t ticks = at ? at->time_since_epoch().count() : 0;
    if (wake_at_.exchange(ticks) != ticks)
      waitset_.wake();
  }
}

void LockstepMember::run_ticked_steps() {
  static const RosterSenders kNone;
  // The ticked steps in order, each once its inputs are there.
  while (!ahead_.empty()) {
    const hydestoc_msg_Tick& tick = ahead_.begin()->second;
    const auto place = places_.find(tick.campaign);
    const auto began = ExecutionBatch::Clock::now();
    const StepStatus status =
        handlers_.step(tick, place == places_.end() ? kNone : place->second.senders);
    if (status == StepStatus::kWaiting)
      return;
    execution_.add(tick.campaign, tick.episode, tick.step, ExecutionBatch::Clock::now() - began);
    last_done_ = tick.step;
    last_over_ = status == StepStatus::kEpisodeOver;
    if (reports(tick, last_over_))
      report_done(tick.step, tick.attempt, last_over_);
    // Execution times go after the step's report, off its path.
    if (last_over_) {
      execution_.send_all();
      ahead_.clear();
    } else {
      execution_.send_full();
      ahead_.erase(ahead_.begin());
    }
  }
}

std::chrono::nanoseconds LockstepMember::time_to_wait() const {
  constexpr std::chrono::nanoseconds kLongest = std::chrono::seconds(1);
  const std::int64_t at = wake_at_.load();
  if (at == 0)
    return kLongest;
  const auto left = std::chrono::steady_clock::time_point(std::chrono::steady_clock::duration(at)) -
                    std::chrono::steady_clock::now();
  return std::clamp<std::chrono::nanoseconds>(left, std::chrono::nanoseconds(0), kLongest);
}

int LockstepMember::run(const StopSignal& stop) {
  say_hello(false);
  spdlog::info("{}: joined rig {} as {}", name_, participant_.rig(), identity_.role);
  {
    // Each sample is handled in the thread that receives it (one wake-up
    // per hop); this thread waits for a stop or the retirement.
    ListenerDelivery delivery(waitset_, [this] {
      on_wake();
      if (retired_)
        waitset_.stop();
    });
    delivery.deliver();  // what came before the listeners
    while (!stop.requested() && !retired_) {
      // Bounded, so that a stop is never missed; on a timeout, what
      // depends on time alone is looked at again (another clock gone, a
      // hold's time come).
      if (!waitset_.wait(time_to_wait()))
        delivery.deliver();
      delivery.rethrow_failure();
    }
  }
  report_foreign();
  if (retired_)
    spdlog::info("{}: replaced on the roster; retiring", name_);
  execution_.send_all();  // the listeners have gone: no step runs meanwhile
  say_hello(true);
  hello_.wait_for_acks(std::chrono::milliseconds(500));
  done_.wait_for_acks(std::chrono::milliseconds(500));
  spdlog::info("{}: left", name_);
  return 0;
}

}  // namespace hydestoc::bus
