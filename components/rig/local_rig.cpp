#include "components/rig/local_rig.h"

#include <fmt/format.h>

#include "components/pid/pid_source.h"
#include "sim/base/input_error.h"

namespace hydestoc {

std::map<std::string, GuidanceSource> make_guidance_sources(const RigSetup& setup) {
  std::map<std::string, GuidanceSource> sources;
  sources.emplace(kPidSource, pid_source(setup.gains, setup.vehicle));
  for (const auto& [name, make] : setup.sources)
    sources.emplace(name, make());
  return sources;
}

ScheduledChange parse_scheduled_change(const std::string& text, const std::string& what) {
  const auto colon = text.find(':');
  ScheduledChange out;
  const std::string step = text.substr(0, colon);
  char* end = nullptr;
  const long long parsed = std::strtoll(step.c_str(), &end, 10);
  if (colon == std::string::npos || step.empty() || *end != '\0' || parsed < 0) {
    throw InputError(fmt::format(
        "{}: expected STEP:CHANGE with STEP >= 0 (e.g. 120:rule=pid), got '{}'", what, text));
  }
  out.step = parsed;
  out.change = parse_change(text.substr(colon + 1), what);
  return out;
}

void add_change(std::string& changes, std::int64_t step, const std::string& change) {
  changes += fmt::format("{}{}:{}", changes.empty() ? "" : ";", step, change);
}

LocalRig::LocalRig(const RigSetup& setup)
    : setup_(setup),
      wind_spec_(setup_.wind ? setup_.scenarios.wind(*setup_.wind)
                             : setup_.scenarios.set(setup_.scenario_set).wind),
      dynamics_(setup_.vehicle, setup_.scenarios.rules),
      sources_(make_guidance_sources(setup_)),
      arbiter_(setup_.arbiter, setup_.vehicle) {}

EpisodeRecord LocalRig::run_episode(std::uint64_t base_seed, std::uint64_t index,
                                    const StepObserver& observer) {
  begin_episode(base_seed, index);
  while (!done())
    step({}, observer);
  return record();
}

const Measurement& LocalRig::begin_episode(std::uint64_t base_seed, std::uint64_t index) {
  record_ = EpisodeRecord{};
  const auto drops = setup_.drops.find(index);
  drops_ = drops == setup_.drops.end() ? nullptr : &drops->second;
  record_.scenario = plan_episode(setup_.scenarios, setup_.scenario_set, setup_.wind.value_or(""),
                                  setup_.vehicle, base_seed, index);
  const Scenario& sc = record_.scenario;

  state_ = dynamics_.reset(sc);
  sensor_.reset(sc);
  wind_.reset(sc);
  for (auto& [name, source] : sources_)
    source.reset();
  arbiter_.reset();
  commands_.clear();
  record_.flown = arbiter_.settings();
  sense();
  return measurement_;
}

void LocalRig::sense() {
  // Merged like the DDS clock's schedule, so both record the same.
  std::optional<ArbiterChange> now;
  for (const ScheduledChange& change : setup_.schedule) {
    if (change.step == state_.step)
      now = merged(now.value_or(ArbiterChange{}), change.change);
  }
  if (now) {
    arbiter_.apply(*now);
    if (state_.step == 0)
      record_.flown = arbiter_.settings();
    else
      add_change(record_.changes, state_.step, change_text(*now));
  }
  wind_force_ = wind_.force(state_);
  measurement_ = sensor_.measure(state_);
}

const Measurement& LocalRig::step(const GuidanceCommands& external, const StepObserver& observer) {
  for (auto& [name, source] : sources_) {
    if (const std::optional<ActuatorCommand> c = source.command(measurement_))
      commands_[name] = *c;
    else
      commands_.erase(name);
  }
  for (const auto& [name, command] : external)
    commands_[name] = command;
  bool dropped_any = false;
  if (drops_) {
    if (const auto dropped = drops_->find(state_.step); dropped != drops_->end()) {
      for (const std::string& name : dropped->second)
        commands_.erase(name);
      dropped_any = true;
    }
  }

  Selection selection;
  static const std::string open_loop_source = "open_loop";
  if (setup_.open_loop) {
    selection.command = setup_.open_loop;
    selection.source = open_loop_source;
    selection.fs_commanded = setup_.open_loop->fs;
  } else {
    selection = dropped_any ? arbiter_.select_or_hold(measurement_, commands_)
                            : arbiter_.select(measurement_, commands_);
  }
  for (const auto& [name, command] : external) {
    if (!sources_.count(name))
      commands_.erase(name);  // a caller's command holds for its step only
  }
  if (!selection.command) {
    dynamics_.abort_as_rig_fault("no usable guidance command");
    return measurement_;
  }
  if (observer)
    observer(StepRecord{state_, measurement_, wind_force_, *selection.command,
                        selection.fs_commanded, selection.source});
  state_ = dynamics_.step(*selection.command, wind_force_);
  if (!done())
    sense();
  return measurement_;
}

EpisodeRecord LocalRig::record() const {
  EpisodeRecord out = record_;
  out.result = dynamics_.result();
  out.fallbacks = arbiter_.fallbacks();
  out.final_state = state_;
  return out;
}

}  // namespace hydestoc
