#include "components/clock/lockstep_clock.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>

#include "components/bus/convert.h"
#include "components/bus/node_setup.h"
#include "components/bus/roles.h"
#include "components/rig/campaign.h"
#include "components/rig/campaign_record.h"
#include "components/rig/progress.h"
#include "sim/base/input_error.h"
#include "sim/base/rng.h"
#include "sim/base/staged_dir.h"
#include "sim/fitness.h"

namespace hydestoc {

using bus::copy_text;

namespace {

constexpr const char* kDynamics = bus::kDynamicsRole;
constexpr const char* kSensor = bus::kSensorRole;
constexpr const char* kArbiter = bus::kArbiterRole;
constexpr const char* kWind = bus::kWindRole;
constexpr const char* kGuidance = bus::kGuidanceRole;

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names)
    out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

LockstepClock::LockstepClock(bus::NodeRuntime& node, CampaignOptions options, ClockTiming timing)
    : node_(node),
      options_(std::move(options)),
      setup_(make_rig_setup(options_, /*policy_here=*/false)),
      timing_(timing),
      roster_writer_(node.participant()),
      start_writer_(node.participant()),
      tick_writer_(node.participant()),
      ack_writer_(node.participant()),
      hello_reader_(node.participant()),
      done_reader_(node.participant()),
      result_reader_(node.participant()),
      control_reader_(node.participant()),
      rival_roster_reader_(node.participant(), /*others_only=*/true) {
  const WindSpec& wind = setup_.wind ? setup_.scenarios.wind(*setup_.wind)
                                     : setup_.scenarios.set(setup_.scenario_set).wind;
  wind_name_ = wind.name;
  wind_needed_ = !wind.components.empty();
  for (const std::string* name : {&options_.scenario, &wind_name_}) {
    if (name->size() > 31) {
      throw InputError(fmt::format("'{}': names on the wire hold at most 31 characters", *name));
    }
  }
  if (options_.first_episode + options_.episodes > (1ULL << 31)) {
    throw InputError("--first-episode/--episodes: episode indices must stay below 2^31");
  }
  config_digest_ =
      config_digest(options_.vehicle_file, options_.scenarios_file, options_.gains_file);
  for (const ScheduledChange& c : setup_.schedule)
    schedule_.add_every_episode(c.step, c.change);
  // Tells this clock's samples from an earlier run's; it never enters a result.
  campaign_ = static_cast<std::uint32_t>(
      mix_seed(static_cast<std::uint64_t>(::getpid()),
               static_cast<std::uint64_t>(Clock::now().time_since_epoch().count())));
  started_us_ = static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                               std::chrono::system_clock::now().time_since_epoch())
                                               .count());
  for (dds_entity_t c :
       {hello_reader_.condition(), done_reader_.condition(), result_reader_.condition(),
        control_reader_.condition(), rival_roster_reader_.condition()}) {
    node_.waitset().attach(c);
  }
}

void LockstepClock::take_hellos() {
  for (const auto& h : hello_reader_.take_all()) {
    if (!h.valid || h.sample.rig != node_.rig())
      continue;
    const std::string name = h.sample.member;
    const std::string role = h.sample.role;
    const std::optional<bus::ParticipantKey> from = hello_reader_.writer_participant(h.writer);
    const auto known = known_.find(name);
    if (known != known_.end() && known->second.participant != from) {
      // A name is its first announcer's while that member is known: another
      // process announcing it (or saying goodbye for it) is an impostor.
      if (impostors_.insert(name).second) {
        spdlog::warn(
            "{} was announced again by another participant ({}): refused (it belongs to "
            "{})",
            name, from ? bus::participant_text(*from) : "unknown",
            known->second.participant ? bus::participant_text(*known->second.participant)
                                      : "unknown");
      }
      continue;
    }
    if (h.sample.leaving) {
      known_.erase(name);
    } else if (retired_.count(name) || refused_.count(name)) {
      continue;
    } else if (h.sample.config_digest != config_digest_) {
      spdlog::error(
          "{} loaded other vehicle, scenarios or gains files than this clock: not admitted "
          "(give every member and the clock the same files)",
          name);
      refused_.insert(name);
    } else if (role != kDynamics && role != kSensor && role != kArbiter && role != kWind &&
               role != kGuidance) {
      spdlog::warn("{}: unknown role '{}': not admitted", name, role);
      refused_.insert(name);
    } else if (!from) {
      spdlog::warn("{}: its announcement's participant is unknown: not admitted yet", name);
    } else {
      known_[name] = Member{role, h.sample.source, from};
    }
  }
}

template <typename T>
bool LockstepClock::impersonates(const bus::Reader<T>& reader, dds_instance_handle_t writer,
                                 const std::string& member) {
  const auto known = known_.find(member);
  return known != known_.end() && known->second.participant != reader.writer_participant(writer);
}

void LockstepClock::count_foreign(const std::string& what, const std::string& member) {
  if (foreign_++ == 0) {
    spdlog::warn(
        "refused {} under the name {} from a participant that did not announce it "
        "(counted; the total is in the log at the end)",
        what, member);
  }
}

void LockstepClock::drain() {
  take_hellos();
  // Two clocks on one rig would split its members: the one that started
  // later stops, saying why; its members then come over (lockstep_member.h).
  for (const auto& r : rival_roster_reader_.take_all()) {
    if (!r.valid || r.sample.rig != node_.rig() || r.sample.campaign == campaign_)
      continue;
    if (std::pair(r.sample.clock_started_us, r.sample.campaign) <
        std::pair(started_us_, campaign_)) {
      throw std::runtime_error(fmt::format(
          "another clock (campaign {:08x}) is running rig {}: one clock per rig; stop it, or give "
          "this one another --rig",
          r.sample.campaign, node_.rig()));
    }
    spdlog::warn("a later clock (campaign {:08x}) started on rig {}; it stops, this one goes on",
                 r.sample.campaign, node_.rig());
  }
  for (const auto& d : done_reader_.take_all()) {
    if (!d.valid || d.sample.rig != node_.rig() || d.sample.campaign != campaign_)
      continue;
    if (impersonates(done_reader_, d.writer, d.sample.member)) {
      count_foreign("a step done", d.sample.member);
      continue;
    }
    done_[d.sample.member] =
        Done{d.sample.campaign, d.sample.episode, d.sample.step, d.sample.episode_over};
  }
  for (const auto& r : result_reader_.take_all()) {
    if (!r.valid || r.sample.rig != node_.rig() || r.sample.campaign != campaign_ ||
        r.sample.episode != episode_) {
      continue;
    }
    const auto dynamics = roles_.find(kDynamics);
    if (dynamics == roles_.end() || impersonates(result_reader_, r.writer, dynamics->second)) {
      count_foreign("an episode result", dynamics == roles_.end() ? "dynamics" : dynamics->second);
      continue;
    }
    if (r.sample.outcome >= kAllOutcomes.size()) {
      spdlog::warn("refused an episode result with outcome {}", r.sample.outcome);
      continue;
    }
    result_ = r.sample;
  }
  handle_controls();
}

bool LockstepClock::wait_until(const std::function<bool()>& ready, Clock::time_point deadline) {
  drain();
  while (!ready()) {
    if (node_.stop().requested())
      return false;
    const auto now = Clock::now();
    if (now >= deadline)
      return false;
    node_.waitset().wait(deadline - now);
    drain();
  }
  return true;
}

std::vector<std::string> LockstepClock::roster() const {
  std::vector<std::string> out;
  for (const auto& [role, member] : roles_)
    out.push_back(member);
  for (const auto& [source, member] : sources_)
    out.push_back(member);
  return out;
}

void LockstepClock::publish_roster() {
  hydestoc_msg_Roster r{};
  r.rig = node_.rig();
  r.campaign = campaign_;
  r.clock_started_us = started_us_;
  r.version = ++roster_version_;
  const std::vector<std::string> members = roster();
  r.count = static_cast<std::uint32_t>(std::min<std::size_t>(members.size(), 16));
  for (std::uint32_t i = 0; i < r.count; ++i) {
    copy_text(r.members[i], members[i]);
    const auto m = known_.find(members[i]);
    if (m == known_.end())
      continue;  // lost since: nobody may speak for it
    copy_text(r.roles[i], m->second.role);
    if (m->second.participant)
      copy_text(r.participants[i], bus::participant_text(*m->second.participant));
  }
  roster_writer_.write(r);
  spdlog::info("roster v{}: {}", r.version, joined(members));
}

bool LockstepClock::episode_over() const {
  const auto dynamics = roles_.find(kDynamics);
  if (dynamics == roles_.end())
    return false;
  const auto done = done_.find(dynamics->second);
  return done != done_.end() && done->second.episode == episode_ && done->second.episode_over;
}

std::vector<std::string> LockstepClock::missing_roles(bool at_startup) const {
  std::vector<std::string> missing;
  for (const char* role : {kDynamics, kSensor, kArbiter}) {
    if (!roles_.count(role))
      missing.push_back(role);
  }
  // Wind is optional: needed to start, but a lost wind member is not waited for.
  if (at_startup && wind_needed_ && !roles_.count(kWind))
    missing.push_back(kWind);
  // pid is every rule's last fallback; the others are needed to start.
  if (!sources_.count(kPidSource))
    missing.push_back("guidance source 'pid'");
  if (at_startup) {
    for (const std::string& source : needed_sources(setup_)) {
      if (source != kPidSource && !sources_.count(source))
        missing.push_back(fmt::format("guidance source '{}'", source));
    }
  }
  return missing;
}

void LockstepClock::admit(bool episode_boundary, bool publish) {
  bool changed = false;
  for (const auto& [name, m] : known_) {
    const std::vector<std::string> on = roster();
    if (std::find(on.begin(), on.end(), name) != on.end())
      continue;
    if (m.role == kGuidance) {
      // Mid-episode, only a member that has reset for this episode can step.
      const auto d = done_.find(name);
      const bool ready = episode_boundary || (d != done_.end() && d->second.episode == episode_ &&
                                              d->second.step >= -1);
      if (!ready)
        continue;
      const auto old = sources_.find(m.source);
      if (old != sources_.end()) {
        spdlog::info("guidance source '{}' handed over from {} to {}", m.source, old->second, name);
        retired_.insert(old->second);
      } else {
        spdlog::info("guidance source '{}' served by {}", m.source, name);
      }
      sources_[m.source] = name;
      changed = true;
    } else if (roles_.count(m.role)) {
      if (second_members_.insert(name).second) {
        spdlog::warn("{}: a second {} on rig {}, not admitted while {} serves it (one per role)",
                     name, m.role, node_.rig(), roles_.at(m.role));
      }
    } else if (episode_boundary || m.role == kWind) {
      if (m.role == kWind && !wind_needed_)
        continue;
      if (dropped_.erase(name))
        spdlog::info("{} readmitted as {} (it was lost, and came back)", name, m.role);
      roles_[m.role] = name;
      changed = true;
    }
  }
  for (const std::string& name : retired_)
    known_.erase(name);
  if (changed && publish)
    publish_roster();
}

bool LockstepClock::done_by(const std::string& member, std::int64_t step) const {
  const auto d = done_.find(member);
  return d != done_.end() && d->second.episode == episode_ && d->second.step == step;
}

std::vector<std::string> LockstepClock::not_done(std::int64_t step) const {
  std::vector<std::string> out;
  for (const std::string& m : roster()) {
    if (!done_by(m, step))
      out.push_back(m);
  }
  return out;
}

std::string LockstepClock::refusal(const ArbiterChange& change) const {
  if (!change.rule && !change.h_switch_m && !change.tvc)
    return "refused: the request changes nothing";
  for (const std::string& source :
       change.rule ? rule_sources(*change.rule) : std::vector<std::string>{}) {
    if (!sources_.count(source)) {
      return fmt::format("refused: this rig has no guidance source '{}' for mode {}", source,
                         rule_name(*change.rule));
    }
  }
  if (change.h_switch_m && !(*change.h_switch_m >= 0.0))
    return "refused: h_switch must be >= 0 m";
  return "";
}

void LockstepClock::handle_controls() {
  for (const auto& c : control_reader_.take_all()) {
    if (!c.valid || c.sample.rig != node_.rig())
      continue;
    const hydestoc_msg_Control& req = c.sample;
    if (const auto it = answered_.find(req.request); it != answered_.end()) {
      ack_writer_.write(it->second);  // a resend: the same answer, scheduled once
      continue;
    }
    hydestoc_msg_ControlAck ack{};
    ack.rig = node_.rig();
    ack.request = req.request;
    ArbiterChange change;
    std::string message;
    try {
      change = bus::from_msg(req.change);
      message = refusal(change);
    } catch (const InputError& e) {
      message = fmt::format("refused: {}", e.what());
    }
    if (message.empty()) {
      ack.accepted = true;
      if (req.every_episode && req.at_step >= 0) {
        schedule_.add_every_episode(req.at_step, change);
        message = fmt::format("scheduled at step {} of every episode", req.at_step);
      } else if (req.from_episode >= 0) {
        schedule_.add_from(static_cast<std::uint32_t>(req.from_episode), 0, change);
        message = fmt::format("scheduled from episode {} on", req.from_episode);
      } else {
        const std::int64_t at = std::max<std::int64_t>(req.at_step, next_step_);
        schedule_.add_from(episode_, at, change);
        message = fmt::format("applies at episode {} step {}, and from then on", episode_, at);
      }
    }
    copy_text(ack.message, message);
    answered_[req.request] = ack;
    ack_writer_.write(ack);
    spdlog::info("operator request {}: {}", req.request, message);
  }
}

void LockstepClock::publish_tick(std::int64_t step, std::uint32_t attempt, bool roll_call) {
  hydestoc_msg_Tick t{};
  t.roll_call = roll_call;
  t.rig = node_.rig();
  t.campaign = campaign_;
  t.episode = episode_;
  t.step = step;
  t.attempt = attempt;
  for (const auto& [source, member] : sources_) {
    if (t.source_count == 4)
      break;
    copy_text(t.sources[t.source_count], source);
    copy_text(t.source_members[t.source_count], member);
    ++t.source_count;
  }
  t.wind_active = roles_.count(kWind) > 0;
  if (const std::optional<ArbiterChange> change = schedule_.at(episode_, step)) {
    t.has_change = true;
    t.change = bus::to_msg(*change);
    if (attempt == 0 && step == 0)
      flown_ = changed(flown_, *change);
    else if (attempt == 0)
      add_change(changes_, step, change_text(*change));
  }
  tick_writer_.write(t);
}

CampaignColumns LockstepClock::flown_row_columns() const {
  // A row that flew (partly) without its wind says so.
  return flown_columns(flown_, wind_lost_ ? wind_name_ + "(lost)" : wind_name_);
}

EpisodeRow LockstepClock::rig_fault_row(std::uint64_t index, std::int64_t step,
                                        const std::string& why) const {
  EpisodeRow row{
      index,   episode_seed(options_.seed, index), options_.scenario, {}, 0, flown_row_columns(),
      changes_};
  row.result.outcome = Outcome::kRigFault;
  row.result.reason = why;
  row.result.steps = step;
  row.result.time_s = static_cast<double>(step) * setup_.vehicle.step_s;
  row.result.fitness = potential_fitness(row.result, setup_.scenarios.rules.fitness);
  return row;
}

// Handles the members that missed step `step`. A member waits on the ones
// upstream of it (sensor and wind -> guidance -> arbiter -> dynamics), so
// only the earliest stage with a member missing is to blame. Optional ones
// there (wind, guidance sources) are dropped and the barrier re-run; a
// required one, or the loss of the last guidance source, is a rig fault:
// returns false with `fault` naming it. Nobody downstream is touched.
bool LockstepClock::drop_lost(std::int64_t step, std::chrono::milliseconds waited,
                              std::string& fault) {
  const std::vector<std::string> late = not_done(step);
  spdlog::warn("step {} of episode {}: no StepDone from {} within {} ms", step, episode_,
               joined(late), waited.count());
  auto late_in = [&](const std::string& member) {
    return std::find(late.begin(), late.end(), member) != late.end();
  };
  auto role_late = [&](const char* role) {
    const auto it = roles_.find(role);
    return it != roles_.end() && late_in(it->second);
  };
  // A lost dynamics, sensor or arbiter may come back (it was frozen, not
  // dead): announced again, it is readmitted at an episode start. A lost
  // wind stays lost, as the campaign's rows say.
  auto lose_role = [&](const char* role) {
    const std::string& member = roles_.at(role);
    if (std::string_view(role) == kWind)
      retired_.insert(member);
    else
      dropped_.insert(member);
    known_.erase(member);
    roles_.erase(role);
  };
  std::string blamed;
  if (role_late(kSensor)) {
    blamed = fmt::format("sensor ({})", roles_.at(kSensor));
    lose_role(kSensor);
  }
  bool dropped = false;
  if (role_late(kWind)) {
    spdlog::warn("dropped optional member {} (wind): the rest of the campaign has no wind",
                 roles_.at(kWind));
    lose_role(kWind);
    wind_lost_ = true;
    dropped = true;
  }
  if (blamed.empty() && !dropped) {
    for (auto it = sources_.begin(); it != sources_.end();) {
      if (!late_in(it->second)) {
        ++it;
        continue;
      }
      spdlog::warn("dropped guidance source '{}' ({}): the arbiter falls back", it->first,
                   it->second);
      retired_.insert(it->second);
      known_.erase(it->second);
      it = sources_.erase(it);
      dropped = true;
    }
    if (sources_.empty())
      blamed = "the last guidance source";
  }
  if (blamed.empty() && !dropped) {
    for (const char* role : {kArbiter, kDynamics}) {
      if (role_late(role)) {
        blamed = fmt::format("{} ({})", role, roles_.at(role));
        lose_role(role);
        break;
      }
    }
  }
  publish_roster();
  if (blamed.empty())
    return true;
  fault = "lost " + blamed;
  return false;
}

bool LockstepClock::await_replacement(const std::string& role) {
  spdlog::info("waiting {} ms for a new {} to join", timing_.rejoin_timeout.count(), role);
  return wait_until(
      [&] {
        for (const auto& [name, m] : known_) {
          if (m.role == role)
            return true;
        }
        return false;
      },
      Clock::now() + timing_.rejoin_timeout);
}

std::optional<EpisodeRow> LockstepClock::run_episode(std::uint64_t index) {
  episode_ = static_cast<std::uint32_t>(index);
  flown_ = setup_.arbiter;
  changes_.clear();
  result_.reset();
  next_step_ = 0;
  admit(/*episode_boundary=*/true);
  if (!missing_roles().empty())
    return std::nullopt;

  hydestoc_msg_EpisodeStart start{};
  start.rig = node_.rig();
  start.campaign = campaign_;
  start.episode = episode_;
  start.base_seed = options_.seed;
  copy_text(start.scenario, options_.scenario);
  copy_text(start.wind, wind_name_);
  copy_text(start.rule, rule_name(setup_.arbiter.rule));
  start.h_switch_m = setup_.arbiter.h_switch_m;
  start.tvc = setup_.arbiter.tvc;
  start.latch = setup_.arbiter.latch;
  start.blend_steps = setup_.arbiter.blend_steps;
  start.side_modulation = static_cast<std::uint8_t>(setup_.arbiter.side_modulation);
  start_writer_.write(start);

  const Clock::time_point paced_from = Clock::now();
  for (std::int64_t step = -1;; ++step) {
    std::uint32_t attempt = 0;
    if (step >= 0) {
      admit(false);
      if (timing_.realtime_factor > 0.0) {
        const auto due =
            paced_from +
            std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                static_cast<double>(step) * setup_.vehicle.step_s / timing_.realtime_factor));
        wait_until([] { return false; }, due);
      }
      next_step_ = step + 1;
      publish_tick(step, attempt, /*roll_call=*/false);
    }
    const Clock::time_point ticked = Clock::now();
    // Members still in the campaign of a clock that was killed come over
    // when that clock's lease runs out: the first start waits for them.
    const auto deadline = step < 0 && index == options_.first_episode
                              ? std::max(timing_.step_deadline, timing_.startup_timeout)
                              : timing_.step_deadline;
    // A step is done when the dynamics has done it (the end of its chain),
    // or, at an episode start and after a roll call, when every member has.
    bool roll_call = step < 0;
    for (;;) {
      const bool all_done = wait_until(
          [&] {
            const auto dynamics = roles_.find(kDynamics);
            const bool done = roll_call
                                  ? not_done(step).empty()
                                  : dynamics != roles_.end() && done_by(dynamics->second, step);
            return done && (!episode_over() || result_.has_value());
          },
          Clock::now() + deadline);
      if (all_done) {
        if (step >= 0) {
          step_latency_.add(
              std::chrono::duration<double, std::micro>(Clock::now() - ticked).count());
        }
        break;
      }
      if (node_.stop().requested())
        return std::nullopt;
      if (!roll_call) {
        // Ask every member, to name the late stage.
        spdlog::info("step {} of episode {}: not done within {} ms: roll call", step, episode_,
                     deadline.count());
        roll_call = true;
        publish_tick(step, ++attempt, roll_call);
        continue;
      }
      std::string fault;
      if (!drop_lost(step, deadline, fault)) {
        spdlog::error("episode {}: rig fault at step {}: {}", index, step, fault);
        return rig_fault_row(index, std::max<std::int64_t>(step, 0), fault);
      }
      if (step >= 0)
        publish_tick(step, ++attempt, roll_call);
    }
    if (step >= 0 && episode_over())
      break;
  }
  EpisodeRow row{index,
                 episode_seed(options_.seed, index),
                 options_.scenario,
                 bus::from_msg(*result_),
                 result_->fallbacks,
                 flown_row_columns(),
                 changes_};
  return row;
}

void LockstepClock::report_rate(Clock::duration elapsed) {
  if (step_latency_.count() == 0)
    return;
  const double seconds = std::chrono::duration<double>(elapsed).count();
  const double rate = static_cast<double>(step_latency_.count()) / seconds;
  spdlog::info(
      "lockstep: {} steps in {:.2f} s: {:.0f} steps/s ({:.1f}x real time); step latency p50 "
      "{:.0f} us, p99 {:.0f} us",
      step_latency_.count(), seconds, rate, rate * setup_.vehicle.step_s,
      step_latency_.quantile(0.5), step_latency_.quantile(0.99));
}

int LockstepClock::run() {
  // Wait for the members the campaign needs.
  spdlog::info("rig {}: waiting up to {} ms for the members", node_.rig(),
               timing_.startup_timeout.count());
  std::optional<StagedDir> out;
  out.emplace(options_.out, options_.replace);  // refuses a bad --out before any wait
  const bool complete = wait_until(
      [&] {
        admit(true, /*publish=*/false);
        return missing_roles(true).empty();
      },
      Clock::now() + timing_.startup_timeout);
  if (!complete) {
    if (node_.stop().requested())
      return 1;
    spdlog::error("rig {}: missing after {} ms: {}", node_.rig(), timing_.startup_timeout.count(),
                  joined(missing_roles(true)));
    return 1;
  }

  publish_roster();
  CampaignRecord record(options_, flown_columns(setup_.arbiter, wind_name_));
  Progress progress("episodes", options_.episodes);
  int status = 0;
  const Clock::time_point campaign_start = Clock::now();
  for (std::uint64_t i = 0; i < options_.episodes; ++i) {
    const std::uint64_t index = options_.first_episode + i;
    std::optional<EpisodeRow> row = run_episode(index);
    if (!row) {
      if (node_.stop().requested()) {
        spdlog::error("stopped by a signal after {} episodes; nothing written",
                      record.rows().size());
        return 1;
      }
      spdlog::error("cannot go on: missing {}", joined(missing_roles()));
      status = 1;
      break;
    }
    const bool fault = row->result.outcome == Outcome::kRigFault;
    record.add(std::move(*row));
    progress.update(i + 1, fmt::format("{} landed", record.landed()));
    if (fault) {
      const std::vector<std::string> missing = missing_roles();
      if (!missing.empty() &&
          !await_replacement(missing.front().rfind("guidance", 0) == 0 ? kGuidance
                                                                       : missing.front())) {
        spdlog::error("campaign stopped after {} episodes: no replacement for {}",
                      record.rows().size(), joined(missing));
        status = 1;
        break;
      }
    }
  }
  report_rate(Clock::now() - campaign_start);
  if (foreign_ > 0)
    spdlog::warn(
        "refused {} sample(s) under members' names from participants that did not "
        "announce them",
        foreign_);
  if (status != 0) {
    // What ran is kept for the record, beside the run folder, never over it.
    std::filesystem::path partial = options_.out;
    partial += ".incomplete";
    out.reset();
    out.emplace(partial, /*replace=*/true);
    spdlog::error("the campaign is incomplete: {} not written; the {} episodes run are in {}",
                  options_.out.string(), record.rows().size(), partial.string());
  }
  const Summary summary = record.write(out->path());
  out->commit();
  if (status != 0)
    return status;
  fmt::print("{} on {} over DDS, rig {} ({} episodes from seed {}):\n{}", options_.controller,
             options_.scenario, node_.rig(), record.rows().size(), options_.seed,
             summary_table(summary));
  return status;
}

}  // namespace hydestoc
