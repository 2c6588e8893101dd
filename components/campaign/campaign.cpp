#include "components/campaign/campaign.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>

#include "components/campaign/campaign_record.h"
#include "components/campaign/progress.h"
#include "components/campaign/trajectory_csv.h"
#include "sim/base/fnv.h"
#include "sim/base/input_error.h"
#include "sim/base/parallel_for.h"
#include "sim/base/staged_dir.h"
#include "sim/base/tool_main.h"

namespace hydestoc {

namespace fs = std::filesystem;

void add_arbiter_options(CLI::App& app, CampaignOptions& o) {
  app.add_flag("--latch", o.latch, "HYDESTOC: once PID takes over it keeps the vehicle");
  app.add_option("--blend-steps", o.blend_steps,
                 "bumpless handover: blend a change of guidance source over N steps (0: none)")
      ->check(CLI::Range(0, 600))
      ->capture_default_str();
  app.add_option("--side-modulation", o.side_modulation,
                 "side thrusters inside the dead band: off or sigma-delta (pulses whose mean is "
                 "the command)")
      ->capture_default_str();
}

void add_guidance_options(CLI::App& app, CampaignOptions& o) {
  app.add_option("--controller", o.controller,
                 fmt::format("guidance rule: a source ({}), hydestoc (ddpg over pid) or "
                             "UPPER/LOWER (e.g. ddpg/mpc: ddpg above --h-switch, mpc below)",
                             fmt::join(guidance_source_names(), ", ")))
      ->capture_default_str();
  app.add_option("--h-switch", o.h_switch_m,
                 "switching altitude of an UPPER/LOWER rule, m (lower foot)")
      ->capture_default_str();
  app.add_option("--tvc", o.tvc, "thrust vector control: on or off")->capture_default_str();
  add_arbiter_options(app, o);
  for (const SourceKind& kind : guidance_source_kinds())
    app.add_option(kind.settings_flag, o.settings_files[kind.name],
                   fmt::format("{} (for rules with {})", kind.settings_help, kind.name));
}

void add_campaign_options(CLI::App& app, CampaignOptions& o) {
  add_guidance_options(app, o);
  app.add_option("--scenario", o.scenario, "scenario set of the scenarios file")
      ->capture_default_str();
  app.add_option("--episodes", o.episodes, "number of episodes")->capture_default_str();
  app.add_option("--first-episode", o.first_episode,
                 "index of the first episode (re-run episode K alone: --first-episode K "
                 "--episodes 1)")
      ->capture_default_str();
  app.add_option("--seed", o.seed, "base seed of the campaign")->capture_default_str();
  app.add_option("--wind", o.wind, "a wind of the scenarios file, replacing the set's own");
  app.add_option("--vehicle", o.vehicle_file, "vehicle file (default: the shipped one)");
  app.add_option("--scenarios", o.scenarios_file, "scenarios file (default: the shipped one)");
  app.add_option("--gains", o.gains_file, "PID gains file (default: the shipped one)");
  app.add_option("--switch-at", o.switch_at,
                 "STEP:CHANGE, a live change at a step of every episode "
                 "(mode=RULE as --controller, h_switch=M, tvc=on|off, joined by '+')");
  app.add_option("--trajectories", o.trajectories,
                 "episode indices whose per-step trajectories to write")
      ->delimiter(',');
  app.add_option("--out", o.out, "run folder to write")->required();
  app.add_flag("--replace", o.replace, "replace the run folder if it exists");
}

void add_jobs_option(CLI::App& app, CampaignOptions& o) {
  app.add_option("--jobs", o.jobs, "worker threads over the episodes (the same files for any)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
}

namespace {

void check_sources_known(const GuidanceRule& rule, const std::string& what) {
  for (const std::string& name : rule_sources(rule)) {
    if (name != kPidSource)
      guidance_source_kind(name, what);  // refuses an unknown one
  }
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
  setup.arbiter.rule = parse_rule(o.controller, "--controller");
  check_sources_known(setup.arbiter.rule, "--controller");
  if (!(o.h_switch_m >= 0.0) || !std::isfinite(o.h_switch_m)) {
    throw InputError(
        fmt::format("--h-switch: expected a height >= 0 in metres, got {}", o.h_switch_m));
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
      check_sources_known(*setup.schedule.back().change.rule, "--switch-at mode");
  }
  const std::set<std::string> needed = needed_sources(setup);
  for (const SourceKind& kind : guidance_source_kinds()) {
    const fs::path file = settings_file(o, kind.name);
    const bool flown_here = needed.count(kind.name) && !flown_elsewhere.count(kind.name);
    if (flown_here && file.empty() && kind.shipped_file.empty()) {
      // Refuse rather than silently fly PID where this source was asked for.
      throw InputError(
          fmt::format("--controller/--switch-at: a rule with {} needs {}: give {} FILE", kind.name,
                      kind.settings_what, kind.settings_flag));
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
  const nlohmann::ordered_json campaign{
      {"controller", o.controller},
      {"scenario", o.scenario},
      {"episodes", o.episodes},
      {"first_episode", o.first_episode},
      {"seed", o.seed},
      {"h_switch_m", o.h_switch_m},
      {"tvc", o.tvc},
      {"latch", o.latch},
      {"blend_steps", o.blend_steps},
      {"side_modulation", o.side_modulation},
      {"wind", wind},
      {"switch_at", o.switch_at},
      {"command", o.command},
      {"config_digest",
       fmt::format("{:016x}", config_digest(o.vehicle_file, o.scenarios_file, o.gains_file))},
      {"source_settings", sources},
      {"version", hydestoc_version()}};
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
