#include "components/clock/lockstep_clock.h"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <stdexcept>
#include <thread>

#include "components/bus/convert.h"
#include "components/bus/host_clock.h"
#include "components/bus/node_setup.h"
#include "components/bus/roles.h"
#include "components/campaign/campaign.h"
#include "components/campaign/campaign_record.h"
#include "components/campaign/progress.h"
#include "sim/base/input_error.h"
#include "sim/base/rng.h"
#include "sim/base/staged_dir.h"
#include "sim/fitness.h"

namespace hydestoc {

using bus::copy_text;

namespace {

constexpr const char* kDynamics = bus::kDynamicsRole;
constexpr const char* kWind = bus::kWindRole;
constexpr const char* kGuidance = bus::kGuidanceRole;
constexpr auto kReleaseSlack = std::chrono::microseconds(500);
/// How long a paced campaign's end waits for the last execution times:
/// a member sends them once idle (bus/execution_batch.h), seen within its
/// 1 s wake-up.
constexpr auto kLastExecutionTimes = std::chrono::milliseconds(3000);

}  // namespace

LockstepClock::LockstepClock(bus::NodeRuntime& node, CampaignOptions options, ClockTiming timing)
    : node_(node),
      options_(std::move(options)),
      setup_(make_rig_setup(options_, all_source_names())),
      timing_(timing),
      desk_(node),
      start_writer_(node.participant()),
      tick_writer_(node.participant()),
      result_reader_(node.participant()),
      rival_roster_reader_(node.participant(), /*others_only=*/true),
      planner_({.step_s = setup_.vehicle.step_s,
                .realtime_factor = timing_.realtime_factor,
                .steps_per_tick = timing_.steps_per_tick,
                .max_more_steps = hydestoc_msg_kMaxMoreSteps},
               [this](std::int64_t step) { return schedule_.at(episode_, step); }) {
  const WindSpec& wind = setup_.wind ? setup_.scenarios.wind(*setup_.wind)
                                     : setup_.scenarios.set(setup_.scenario_set).wind;
  wind_name_ = wind.name;
  for (const std::string* name : {&options_.scenario, &wind_name_}) {
    if (name->size() > 31) {
      throw InputError(fmt::format("'{}': names on the wire hold at most 31 characters", *name));
    }
  }
  if (options_.first_episode + options_.episodes > (1ULL << 31)) {
    throw InputError("--first-episode/--episodes: episode indices must stay below 2^31");
  }
  if (timing_.realtime_factor > 0.0) {
    const auto slot = std::chrono::duration_cast<std::chrono::microseconds>(
        std::chrono::duration<double>(setup_.vehicle.step_s / timing_.realtime_factor));
    if (timing_.budget > slot) {
      throw InputError(fmt::format("--budget: {} us is longer than the step's slot, {} us at {}x",
                                   timing_.budget.count(), slot.count(), timing_.realtime_factor));
    }
    step_timing_.emplace(timing_.budget.count() > 0 ? timing_.budget : slot);
    if (timing_.step_timing_rows)
      step_timing_->keep_rows();
    execution_.emplace(node_);
  } else if (timing_.budget.count() > 0 || timing_.step_timing_rows ||
             timing_.overrun == OverrunPolicy::kHold) {
    throw InputError(
        "--budget/--step-timing/--overrun hold: a budget is a paced campaign's (--realtime F)");
  }
  membership_transport_.emplace(node_);
  members_.emplace(
      *membership_transport_,
      config_digest(options_.vehicle_file, options_.scenarios_file, options_.gains_file),
      !wind.components.empty(), needed_sources(setup_));
  for (const ScheduledChange& c : setup_.schedule)
    schedule_.add_every_episode(c.step, c.change);
  if (timing_.overrun == OverrunPolicy::kHold) {
    const std::string host = bus::host_id();
    if (host.empty()) {
      throw InputError(
          "--overrun hold: cannot read /proc/sys/kernel/random/boot_id, which tells the members "
          "on this host from others");
    }
    members_->require_host(host,
                           "--overrun hold: every member must run on the clock's host, since the "
                           "arbiter holds at a CLOCK_MONOTONIC time the clock gives");
    actuator_reader_.emplace(node_.participant());
    node_.waitset().attach(actuator_reader_->condition());
  }
  // Tells this clock's samples from an earlier run's; it never enters a result.
  campaign_ = static_cast<std::uint32_t>(
      mix_seed(static_cast<std::uint64_t>(::getpid()),
               static_cast<std::uint64_t>(Clock::now().time_since_epoch().count())));
  started_us_ = static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(
                                               std::chrono::system_clock::now().time_since_epoch())
                                               .count());
  for (dds_entity_t c : {result_reader_.condition(), rival_roster_reader_.condition()})
    node_.waitset().attach(c);
}

void LockstepClock::drain() {
  own_work_.woke = Clock::now();
  members_->take(campaign_);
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
  for (const auto& r : result_reader_.take_all()) {
    if (!r.valid || r.sample.rig != node_.rig() || r.sample.campaign != campaign_ ||
        r.sample.episode != episode_) {
      continue;
    }
    const std::optional<std::string> dynamics = members_->member_of(kDynamics);
    if (!dynamics || members_->impersonates(result_reader_.writer_participant(r.writer), *dynamics,
                                            "an episode result"))
      continue;
    if (r.sample.outcome >= kAllOutcomes.size()) {
      spdlog::warn("refused an episode result with outcome {}", r.sample.outcome);
      continue;
    }
    result_ = r.sample;
  }
  if (actuator_reader_)
    take_actuator_commands();
  desk_.answer([this](const ArbiterChange& c) { return refusal(c); }, schedule_, episode_,
               planner_.next_step());
}

void LockstepClock::take_actuator_commands() {
  for (const auto& r : actuator_reader_->take_all()) {
    if (!r.valid || r.sample.rig != node_.rig() || r.sample.campaign != campaign_ ||
        r.sample.episode != episode_) {
      continue;
    }
    const std::optional<std::string> arbiter = members_->member_of(bus::kArbiterRole);
    if (!arbiter || members_->impersonates(actuator_reader_->writer_participant(r.writer), *arbiter,
                                           "an actuator command"))
      continue;
    if (!commanded_steps_.insert(r.sample.step).second)
      continue;
    const std::uint32_t held =
        std::min<std::uint32_t>(r.sample.held_count, hydestoc_msg_kMaxSources);
    for (std::uint32_t i = 0; i < held; ++i)
      drops_[episode_][r.sample.step].emplace_back(r.sample.held[i]);
    drop_count_ += held;
  }
}

void LockstepClock::await_actuator_commands(std::int64_t steps) {
  const auto all_in = [&] { return static_cast<std::int64_t>(commanded_steps_.size()) >= steps; };
  if (!wait_until(all_in, Clock::now() + timing_.step_deadline) && !node_.stop().requested()) {
    spdlog::error(
        "episode {}: the arbiter's commands of {} of its {} steps did not come: drops.csv may "
        "lack its drops",
        episode_, steps - static_cast<std::int64_t>(commanded_steps_.size()), steps);
  }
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

void LockstepClock::admit(bool episode_boundary) {
  if (members_->admit(episode_boundary, episode_))
    publish_roster();
}

void LockstepClock::publish_roster() {
  members_->publish_roster(campaign_, started_us_);
}

std::string LockstepClock::refusal(const ArbiterChange& change) const {
  if (!change.rule && !change.h_switch_m && !change.tvc)
    return "refused: the request changes nothing";
  for (const std::string& source :
       change.rule ? rule_sources(*change.rule) : std::vector<std::string>{}) {
    if (!members_->sources().count(source)) {
      return fmt::format("refused: this rig has no guidance source '{}' for mode {}", source,
                         rule_name(*change.rule));
    }
  }
  if (change.h_switch_m && !(*change.h_switch_m >= 0.0))
    return "refused: h_switch must be >= 0 m";
  return "";
}

void LockstepClock::publish_tick(const PlannedTick& tick, std::uint32_t attempt, bool roll_call,
                                 std::int64_t hold_at_us) {
  hydestoc_msg_Tick t{};
  t.roll_call = roll_call;
  t.hold_at_us = hold_at_us;
  t.rig = node_.rig();
  t.campaign = campaign_;
  t.episode = episode_;
  t.step = tick.step;
  t.more_steps = tick.more_steps;
  t.attempt = attempt;
  // Membership admits at most kMaxSources, refusing a further one by name.
  for (const auto& [source, member] : members_->sources()) {
    if (t.source_count == hydestoc_msg_kMaxSources)
      throw std::logic_error("the roster holds more guidance sources than a Tick carries");
    copy_text(t.sources[t.source_count], source);
    copy_text(t.source_members[t.source_count], member);
    ++t.source_count;
  }
  t.wind_active = members_->member_of(kWind).has_value();
  if (tick.change) {
    t.has_change = true;
    t.change = bus::to_msg(*tick.change);
  }
  tick_writer_.write(t);
}

void LockstepClock::publish_ticks(const std::vector<PlannedTick>& ticks, std::uint32_t attempt,
                                  bool roll_call, std::int64_t hold_at_us) {
  for (const PlannedTick& tick : ticks)
    publish_tick(tick, attempt, roll_call, hold_at_us);
}

void LockstepClock::note_change(std::int64_t step) {
  // A step ticked ahead may never be flown (the episode ended before it).
  if (const std::optional<ArbiterChange> change = planner_.change_at(step)) {
    if (step == 0)
      flown_ = changed(flown_, *change);
    else
      add_change(changes_, step, change_text(*change));
  }
}

void LockstepClock::tick_through(std::int64_t step) {
  if (planner_.awaits_go(step)) {
    // Nothing is ticked ahead: the roster may change at this boundary.
    admit(false);
    const std::optional<Clock::time_point> due = planner_.release_time(step);
    if (due) {
      // Serve the bus until just before the release, then sleep to it: a
      // wait set's timeout wakes late by its own slack.
      wait_until([] { return false; }, *due - kReleaseSlack);
      std::this_thread::sleep_until(*due);
      own_work_.woke = Clock::now();
    }
    // Hold: the arbiter flies without what is late at 3/4 of the budget,
    // leaving the last quarter to itself and the dynamics; counted from the
    // Tick going out where that is late (after a stall, the steps that
    // catch up get their time too), and never at step 0, where nothing has
    // been flown to fly again.
    const std::int64_t hold_at_us =
        due && step > 0 && timing_.overrun == OverrunPolicy::kHold
            ? bus::monotonic_us(std::max(*due, Clock::now()) + step_timing_->budget() * 3 / 4)
            : 0;
    publish_ticks(planner_.tick(step), 0, /*roll_call=*/false, hold_at_us);
    if (due && step_timing_) {
      const Clock::time_point sent = Clock::now();
      step_timing_->released(episode_, step, *due, sent);
      own_work_.release = sent - own_work_.woke;
    }
  }
  publish_ticks(
      planner_.tick_ahead(step, {.episode_over = members_->episode_over(episode_, step),
                                 .admission_pending = members_->admission_pending(episode_)}),
      0, /*roll_call=*/false);
}

void LockstepClock::note_barrier(std::int64_t step) {
  // One StepDone can stand for several steps: each is given an equal share
  // of the time since the barrier before them.
  const std::optional<std::string> dynamics = members_->member_of(kDynamics);
  if (dynamics && members_->done_by(*dynamics, episode_, step + 1) &&
      !members_->episode_over(episode_, step))
    return;  // the next step's barrier is seen already: one share for both
  const Clock::time_point now = Clock::now();
  if (step_timing_ && step_timing_->completed(now))
    spdlog::debug("episode {} step {}: an overrun", episode_, step);
  const auto steps = static_cast<std::uint64_t>(step - last_barrier_.step);
  step_latency_.add(std::chrono::duration<double, std::micro>(now - last_barrier_.at).count() /
                        static_cast<double>(steps),
                    steps);
  last_barrier_ = {step, now};
  note_own_work(step);
}

void LockstepClock::note_own_work(std::int64_t step) {
  if (!step_timing_)
    return;
  const Clock::duration work = own_work_.release + (Clock::now() - own_work_.woke);
  step_timing_->execution().add(kClockExecutionLabel, episode_, step,
                                std::chrono::duration<double, std::micro>(work).count());
  own_work_.release = {};
}

void LockstepClock::await_execution_times() {
  // The members on the roster at the end have done every step (a member
  // lost on the way just leaves its histogram short).
  node_.waitset().attach(execution_->condition());
  ExecutionAccount& account = step_timing_->execution();
  const std::vector<std::string> labels = ExecutionCollector::roster_labels(*members_);
  const auto short_of_steps = [&] {
    std::vector<std::string> out;
    for (const std::string& label : labels) {
      if (account.count(label) < step_timing_->steps())
        out.push_back(label);
    }
    return out;
  };
  const bool all = wait_until(
      [&] {
        execution_->take(campaign_, *members_, account);
        return short_of_steps().empty();
      },
      Clock::now() + kLastExecutionTimes);
  if (!all && !node_.stop().requested()) {
    spdlog::warn("execution times: {} short of the {} steps after {} ms", joined(short_of_steps()),
                 step_timing_->steps(), kLastExecutionTimes.count());
  }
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

bool LockstepClock::await_replacement(const std::string& role) {
  spdlog::info("waiting {} ms for a new {} to join", timing_.rejoin_timeout.count(), role);
  return wait_until([&] { return members_->announced(role); },
                    Clock::now() + timing_.rejoin_timeout);
}

std::optional<EpisodeRow> LockstepClock::run_episode(std::uint64_t index) {
  episode_ = static_cast<std::uint32_t>(index);
  flown_ = setup_.arbiter;
  changes_.clear();
  result_.reset();
  commanded_steps_.clear();
  admit(/*episode_boundary=*/true);
  if (!members_->missing(false).empty())
    return std::nullopt;

  hydestoc_msg_EpisodeStart start{};
  start.rig = node_.rig();
  start.campaign = campaign_;
  start.episode = episode_;
  start.base_seed = options_.seed;
  copy_text(start.scenario, options_.scenario);
  copy_text(start.wind, wind_name_);
  bus::put_arbiter_settings(start, setup_.arbiter);
  start_writer_.write(start);

  planner_.start_episode();
  for (std::int64_t step = -1;; ++step) {
    std::uint32_t attempt = 0;
    if (step >= 0) {
      tick_through(step);
      note_change(step);
    }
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
            const std::optional<std::string> dynamics = members_->member_of(kDynamics);
            const bool done = roll_call ? members_->not_done(episode_, step).empty()
                                        : dynamics && members_->done_by(*dynamics, episode_, step);
            return done && (!members_->episode_over(episode_, step) || result_.has_value());
          },
          Clock::now() + deadline);
      if (all_done) {
        if (step >= 0)
          note_barrier(step);
        else
          last_barrier_ = {-1, Clock::now()};
        if (step < 0)
          planner_.release_from(last_barrier_.at);  // so that no episode opens late
        break;
      }
      if (node_.stop().requested())
        return std::nullopt;
      if (!roll_call) {
        // Ask every member, to name the late stage.
        spdlog::info("step {} of episode {}: not done within {} ms: roll call", step, episode_,
                     deadline.count());
        roll_call = true;
        publish_ticks(planner_.retick(step), ++attempt, roll_call);
        continue;
      }
      const std::string fault = members_->drop_late(episode_, step, deadline, wind_lost_);
      publish_roster();
      if (!fault.empty()) {
        spdlog::error("episode {}: rig fault at step {}: {}", index, step, fault);
        return rig_fault_row(index, std::max<std::int64_t>(step, 0), fault);
      }
      if (step >= 0)
        publish_ticks(planner_.retick(step), ++attempt, roll_call);  // with the new roster
    }
    if (step >= 0 && members_->episode_over(episode_, step))
      break;
  }
  if (actuator_reader_)
    await_actuator_commands(result_->steps);
  EpisodeRow row{index,
                 episode_seed(options_.seed, index),
                 options_.scenario,
                 bus::from_msg(*result_),
                 result_->fallbacks,
                 flown_row_columns(),
                 changes_};
  return row;
}

std::string LockstepClock::progress_text(std::uint64_t landed) const {
  std::string text = fmt::format("{} landed", landed);
  if (step_timing_)
    text += fmt::format("; {} overruns; {}", step_timing_->overruns(),
                        step_timing_->execution().text());
  if (actuator_reader_)
    text += fmt::format("; {} drops", drop_count_);
  return text;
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
  if (step_timing_)
    spdlog::info("real time: {}", step_timing_->text());
}

int LockstepClock::run() {
  // Wait for the members the campaign needs.
  spdlog::info("rig {}: waiting up to {} ms for the members", node_.rig(),
               timing_.startup_timeout.count());
  std::optional<StagedDir> out;
  out.emplace(options_.out, options_.replace);  // refuses a bad --out before any wait
  const bool complete = wait_until(
      [&] {
        members_->admit(true, episode_);
        return members_->missing(true).empty();
      },
      Clock::now() + timing_.startup_timeout);
  if (!complete) {
    if (node_.stop().requested())
      return 1;
    spdlog::error("rig {}: missing after {} ms: {}", node_.rig(), timing_.startup_timeout.count(),
                  joined(members_->missing(true)));
    return 1;
  }

  // From here on a member from another host is refused, not the campaign.
  members_->host_refusal_stops(false);
  publish_roster();
  if (execution_) {
    for (const std::string& label : ExecutionCollector::roster_labels(*members_))
      step_timing_->execution().expect(label);
  }
  CampaignRecord record(options_, flown_columns(setup_.arbiter, wind_name_),
                        setup_.source_settings);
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
      spdlog::error("cannot go on: missing {}", joined(members_->missing(false)));
      status = 1;
      break;
    }
    const bool fault = row->result.outcome == Outcome::kRigFault;
    record.add(std::move(*row));
    if (execution_)
      execution_->take(campaign_, *members_, step_timing_->execution());
    progress.update(i + 1, progress_text(record.landed()));
    if (fault) {
      const std::vector<std::string> missing = members_->missing(false);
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
  const Clock::duration flown = Clock::now() - campaign_start;
  if (execution_ && !node_.stop().requested())
    await_execution_times();
  report_rate(flown);
  if (members_->foreign() > 0) {
    spdlog::warn(
        "refused {} sample(s) under members' names from participants that did not "
        "announce them",
        members_->foreign());
  }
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
  if (step_timing_) {
    nlohmann::ordered_json timing = step_timing_->json(
        timing_.realtime_factor, timing_.overrun == OverrunPolicy::kHold ? "hold" : "wait");
    if (actuator_reader_) {
      timing["drops"] = drop_count_;
      write_file_atomically(out->path() / "drops.csv", drops_csv_text(drops_));
    }
    write_file_atomically(out->path() / "timing.json", timing.dump(2) + "\n");
    if (timing_.step_timing_rows)
      write_file_atomically(out->path() / "step_timing.csv", step_timing_->rows_csv());
  }
  out->commit();
  if (status != 0)
    return status;
  fmt::print("{} on {} over DDS, rig {} ({} episodes from seed {}):\n{}", options_.rule,
             options_.scenario, node_.rig(), record.rows().size(), options_.seed,
             summary_table(summary));
  return status;
}

}  // namespace hydestoc
