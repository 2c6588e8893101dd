#include "components/rig/local_rig.h"

#include <fmt/format.h>

#include "components/rig/results.h"
#include "sim/base/input_error.h"

namespace hydestoc {

ScheduledChange parse_scheduled_change(const std::string& text, const std::string& what) {
  const auto colon = text.find(':');
  ScheduledChange out;
  const std::string step = text.substr(0, colon);
  char* end = nullptr;
  const long long parsed = std::strtoll(step.c_str(), &end, 10);
  if (colon == std::string::npos || step.empty() || *end != '\0' || parsed < 0) {
    throw InputError(fmt::format(
        "{}: expected STEP:CHANGE with STEP >= 0 (e.g. 120:mode=pid), got '{}'", what, text));
  }
  out.step = parsed;
  out.change = parse_change(text.substr(colon + 1), what);
  return out;
}

LocalRig::LocalRig(const RigSetup& setup)
    : setup_(setup),
      set_(&setup_.scenarios.set(setup_.scenario_set)),
      wind_spec_(setup_.wind ? setup_.scenarios.wind(*setup_.wind) : set_->wind),
      dynamics_(setup_.vehicle, setup_.scenarios.rules),
      sources_(make_guidance_sources(setup_)),
      arbiter_(setup_.arbiter, setup_.vehicle) {}

EpisodeRecord LocalRig::run_episode(std::uint64_t base_seed, std::uint64_t index,
                                    const StepObserver& observer) {
  EpisodeRecord record;
  record.scenario = draw_scenario(*set_, setup_.vehicle, base_seed, index);
  record.scenario.wind = wind_spec_;
  const Scenario& sc = record.scenario;

  VehicleState state = dynamics_.reset(sc);
  sensor_.reset(sc.sensor, sc.seed);
  wind_.reset(sc.wind, sc.seed);
  for (auto& [name, source] : sources_)
    source.reset();
  arbiter_.reset();

  GuidanceCommands commands;
  const std::string open_loop_source = "open_loop";
  record.flown = arbiter_.settings();
  while (!dynamics_.done()) {
    // Merged like the DDS clock's schedule, so both record the same.
    std::optional<ArbiterChange> now;
    for (const ScheduledChange& change : setup_.schedule) {
      if (change.step == state.step)
        now = merged(now.value_or(ArbiterChange{}), change.change);
    }
    if (now) {
      arbiter_.apply(*now);
      if (state.step == 0)
        record.flown = arbiter_.settings();
      else
        add_change(record.changes, state.step, change_text(*now));
    }
    const WindForce wind = wind_.force(state);
    const Measurement measurement = sensor_.measure(state);
    for (auto& [name, source] : sources_) {
      if (const std::optional<ActuatorCommand> c = source.command(measurement))
        commands[name] = *c;
      else
        commands.erase(name);
    }

    Selection selection;
    if (setup_.open_loop) {
      selection.command = setup_.open_loop;
      selection.source = open_loop_source;
      selection.fs_commanded = setup_.open_loop->fs;
    } else {
      selection = arbiter_.select(measurement, commands);
    }
    if (!selection.command) {
      dynamics_.abort_as_rig_fault("no usable guidance command");
      break;
    }
    if (observer)
      observer(StepRecord{state, measurement, wind, *selection.command, selection.fs_commanded,
                          selection.source});
    state = dynamics_.step(*selection.command, wind);
  }
  record.result = dynamics_.result();
  record.fallbacks = arbiter_.fallbacks();
  record.final_state = state;
  return record;
}

}  // namespace hydestoc
