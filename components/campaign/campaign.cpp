#include "components/campaign/campaign.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>

#include "components/campaign/campaign_record.h"
#include "components/campaign/drops_csv.h"
#include "components/campaign/progress.h"
#include "components/campaign/trajectory_csv.h"
#include "sim/base/fnv.h"
#include "sim/base/input_error.h"
#include "sim/base/parallel_for.h"
#include "sim/base/staged_dir.h"
#include "sim/base/tool_main.h"

namespace hydestoc {

namespace fs = std::filesystem;

namespace {

void check_sources_known(const GuidanceRule& rule, const std::string& what) {
  for (const std::string& name : rule_sources(rule)) {
    if (name != kPidSource)
      guidance_source_kind(name, what);  // refuses an unknown one
  }
}

/// --drops: the file's drops, each in the campaign's episodes and of a
/// source there is.
DroppedCommands drops_in_campaign(const CampaignOptions& o) {
  DroppedCommands drops = read_drops_csv(o.drops);
  const std::set<std::string> sources = all_source_names();
  for (const auto& [episode, steps] : drops) {
    if (episode < o.first_episode || episode >= o.first_episode + o.episodes) {
      throw InputError(fmt::format(
          "--drops: {} drops commands in episode {}, not in this campaign "
          "({}..{})",
          o.drops.string(), episode, o.first_episode, o.first_episode + o.episodes - 1));
    }
    for (const auto& [step, names] : steps) {
      for (const std::string& name : names) {
        if (!sources.count(name)) {
          throw InputError(fmt::format("--drops: {}: episode {} step {}: no guidance source '{}'",
                                       o.drops.string(), episode, step, name));
        }
      }
    }
  }
  return drops;
}

}  // namespace

RigSetup make_rig_setup(const CampaignOptions& o, const std::set<std::string>& flown_elsewhere) {
  RigSetup setup;
  setup.vehicle = load_vehicle_config(or_shipped(o.vehicle_file, "vehicle.yaml"));
  setup.scenarios = load_scenario_file(or_shipped(o.scenarios_file, "scenarios.yaml"));
  setup.gains = load_pid_gains(or_shipped(o.gains_file, "pid_gains.yaml"));
  setup.scenario_set = o.scenario;
  setup.scenarios.set(o.scenario);  // refuses an unknown name
  if (!o.wind.empty()) {
    setup.scenarios.wind(o.wind);
    setup.wind = o.wind;
  }
  setup.arbiter.rule = parse_rule(o.rule, "--rule");
  check_sources_known(setup.arbiter.rule, "--rule");
  if (!(o.h_switch_m >= 0.0) || !std::isfinite(o.h_switch_m)) {
    throw InputError(
        fmt::format("--h-switch-m: expected a height >= 0 in metres, got {}", o.h_switch_m));
  }
  setup.arbiter.h_switch_m = o.h_switch_m;
  if (o.tvc != "on" && o.tvc != "off") {
    throw InputError(fmt::format("--tvc: expected on or off, got '{}'", o.tvc));
  }
  setup.arbiter.tvc = o.tvc == "on";
  setup.arbiter.latch = o.latch;
  setup.arbiter.blend_steps = o.blend_steps;
  setup.arbiter.side_modulation = parse_side_modulation(o.side_modulation, "--side-modulation");
  for (const std::string& text : o.switch_at) {
    setup.schedule.push_back(parse_scheduled_change(text, "--switch-at"));
    if (setup.schedule.back().change.rule)
      check_sources_known(*setup.schedule.back().change.rule, "--switch-at rule");
  }
  if (!o.drops.empty())
    setup.drops = drops_in_campaign(o);
  const std::set<std::string> needed = needed_sources(setup);
  for (const SourceKind& kind : guidance_source_kinds()) {
    const fs::path file = settings_file(o, kind.name);
    const bool flown_here = needed.count(kind.name) && !flown_elsewhere.count(kind.name);
    if (flown_here && file.empty() && kind.shipped_file.empty()) {
      // Refuse rather than silently fly PID where this source was asked for.
      throw InputError(fmt::format("--rule/--switch-at: a rule with {} needs {}: give {} FILE",
                                   kind.name, kind.settings_what, kind.settings_flag));
    }
    if (file.empty() && !flown_here)
      continue;
    const fs::path path = or_shipped(file, kind.shipped_file.c_str());
    setup.sources.emplace(kind.name, kind.load(path, setup.vehicle));
    setup.source_settings[kind.name] = {file.empty() ? kind.shipped_file : file.string(),
                                        file.empty(), fnv1a64(read_file(path))};
  }
  if (o.episodes == 0)
    throw InputError("--episodes: expected at least 1, got 0");
  return setup;
}

fs::path settings_file(const CampaignOptions& o, const std::string& source) {
  const auto given = o.settings_files.find(source);
  return given == o.settings_files.end() ? fs::path{} : given->second;
}

std::set<std::string> needed_sources(const RigSetup& setup) {
  std::set<std::string> out;
  for (const std::string& source : rule_sources(setup.arbiter.rule))
    out.insert(source);
  for (const ScheduledChange& c : setup.schedule) {
    if (c.change.rule) {
      for (const std::string& source : rule_sources(*c.change.rule))
        out.insert(source);
    }
  }
  return out;
}

CampaignColumns flown_columns(const ArbiterSettings& s, const std::string& wind) {
  return CampaignColumns{rule_name(s.rule), s.h_switch_m, s.tvc, wind};
}

std::string campaign_json(const CampaignOptions& o, const std::string& wind,
                          const std::map<std::string, SourceSettingsRecord>& source_settings) {
  nlohmann::ordered_json sources = nlohmann::ordered_json::object();
  for (const auto& [name, r] : source_settings) {
    sources[name] = {
        {"file", r.file}, {"shipped", r.shipped}, {"digest", fmt::format("{:016x}", r.digest)}};
  }
  nlohmann::ordered_json campaign = recorded_options(o);
  campaign["wind"] = wind;  // the one flown
  campaign["command"] = o.command;
  campaign["config_digest"] =
      fmt::format("{:016x}", config_digest(o.vehicle_file, o.scenarios_file, o.gains_file));
  campaign["source_settings"] = sources;
  campaign["version"] = hydestoc_version();
  return campaign.dump(2) + "\n";
}

CampaignOutcome run_local_campaign(const CampaignOptions& o) {
  const RigSetup setup = make_rig_setup(o);
  for (std::uint64_t index : o.trajectories) {
    if (index < o.first_episode || index >= o.first_episode + o.episodes) {
      throw InputError(fmt::format("--trajectories: episode {} is not in this campaign ({}..{})",
                                   index, o.first_episode, o.first_episode + o.episodes - 1));
    }
  }
  if (o.jobs < 1)
    throw InputError(fmt::format("--jobs: expected at least 1, got {}", o.jobs));
  StagedDir out(o.out, o.replace);
  // Each worker flies on a rig of its own; a row lands in its episode's
  // slot, and an episode depends only on its seed and index, so the files
  // are the same bytes for any number of workers.
  std::vector<std::optional<LocalRig>> rigs(static_cast<std::size_t>(o.jobs));
  rigs[0].emplace(setup);
  const std::string wind = rigs[0]->wind_name();
  const CampaignColumns columns = flown_columns(setup.arbiter, wind);
  if (!o.trajectories.empty())
    fs::create_directories(out.path() / "trajectories");

  std::vector<std::optional<EpisodeRow>> slots(o.episodes);
  Progress progress("episodes", o.episodes);
  std::mutex mutex;  // guards the slots and the counts
  std::uint64_t done = 0, landed = 0;
  parallel_for(o.episodes, o.jobs, [&](int worker, std::size_t i) {
    std::optional<LocalRig>& rig = rigs[static_cast<std::size_t>(worker)];
    if (!rig)
      rig.emplace(setup);
    const std::uint64_t index = o.first_episode + i;
    const bool record =
        std::find(o.trajectories.begin(), o.trajectories.end(), index) != o.trajectories.end();
    TrajectoryCsv trajectory;
    StepObserver observer;
    if (record)
      observer = [&trajectory](const StepRecord& r) { trajectory.add(r); };
    const EpisodeRecord rec = rig->run_episode(o.seed, index, observer);
    if (record) {
      trajectory.add_final(rec.final_state);
      write_file_atomically(out.path() / "trajectories" / fmt::format("episode_{:06d}.csv", index),
                            trajectory.text());
    }
    spdlog::debug("episode {}: {} ({}), miss {:.3f} m, td_vy {:.2f} m/s", index,
                  outcome_name(rec.result.outcome), rec.result.reason, rec.result.miss_m,
                  rec.result.td_vy_mps);
    const std::lock_guard lock(mutex);
    slots[i] = EpisodeRow{index,      rec.scenario.seed, rec.scenario.set_name,
                          rec.result, rec.fallbacks,     flown_columns(rec.flown, wind),
                          rec.changes};
    landed += rec.result.outcome == Outcome::kLanded ? 1 : 0;
    progress.update(++done, fmt::format("{} landed", landed));
  });

  CampaignRecord record(o, columns, setup.source_settings);
  for (std::optional<EpisodeRow>& slot : slots)
    record.add(std::move(*slot));
  const Summary summary = record.write(out.path());
  out.commit();
  return {summary, record.rows()};
}

}  // namespace hydestoc
