#pragma once

// A Monte Carlo campaign on the local rig: N episodes of a scenario set from
// a base seed under one controller configuration, written to a run folder
// (episodes.csv, summary.json, summary.txt, campaign.json, and per-step
// trajectories of chosen episodes) that appears complete or not at all.
// The command-line options are shared with every tool that runs campaigns.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "components/campaign/results.h"
#include "components/rig/local_rig.h"
#include "sim/base/config_dir.h"

namespace hydestoc {

/// What the user asks for on the command line.
struct CampaignOptions {
  std::string controller = "pid";
  std::string scenario = "reference";
  std::uint64_t episodes = 100;
  std::uint64_t first_episode = 0;
  std::uint64_t seed = 1;
  double h_switch_m = 8.0;
  std::string tvc = "on";
  bool latch = false;
  int blend_steps = 0;
  std::string side_modulation = "off";
  std::string wind;  ///< empty: the set's own
  std::filesystem::path vehicle_file;
  std::filesystem::path scenarios_file;
  std::filesystem::path gains_file;
  /// Each guidance source's settings file, by source name (the kind's
  /// settings flag, e.g. --policy for ddpg); absent or empty: the shipped one.
  std::map<std::string, std::filesystem::path> settings_files;
  std::vector<std::string> switch_at;
  std::vector<std::uint64_t> trajectories;
  std::filesystem::path out;
  bool replace = false;
  int jobs = 1;  ///< local-rig worker threads; the same files for any count
  /// What asked for the campaign (recorded_command(), or the Python call),
  /// for the record in campaign.json.
  std::string command;
};

/// Adds the arbiter's engineering switches: --latch, --blend-steps and
/// --side-modulation.
void add_arbiter_options(CLI::App& app, CampaignOptions& options);
/// Adds how the vehicle is guided: --controller, --h-switch, --tvc, the
/// arbiter's options and each guidance source's settings flag (--policy,
/// --mpc, ...).
void add_guidance_options(CLI::App& app, CampaignOptions& options);
/// Adds the guidance options and --scenario, --episodes, --first-episode,
/// --seed, --wind, --vehicle, --scenarios, --gains, --switch-at,
/// --trajectories, --out and --replace.
void add_campaign_options(CLI::App& app, CampaignOptions& options);

/// Loads and validates every file and argument; throws InputError. The
/// sources the rules fly are made from their settings files, but for those
/// in `flown_elsewhere` (the DDS clock's are all other processes; the Python
/// caller may fly ddpg itself): their files are loaded only when given.
RigSetup make_rig_setup(const CampaignOptions& options,
                        const std::set<std::string>& flown_elsewhere = {});

/// The guidance sources the campaign's rules (its controller, its scheduled
/// changes) fly.
std::set<std::string> needed_sources(const RigSetup& setup);
/// The settings file given for `source` (its kind's flag); empty: none.
std::filesystem::path settings_file(const CampaignOptions& options, const std::string& source);
/// The configuration columns of a campaign or of an episode flown with
/// `settings` (live changes applied).
CampaignColumns flown_columns(const ArbiterSettings& settings, const std::string& wind);

struct CampaignOutcome {
  Summary summary;
  std::vector<EpisodeRow> rows;  ///< in episode order
};

/// campaign.json: the configuration asked for (the rule, set, seed,
/// switches, `wind` the one flown), the command, the digest of the vehicle,
/// scenarios and gains files (config_digest), the settings file each source
/// made here was made from, and the version and build.
std::string campaign_json(const CampaignOptions& options, const std::string& wind,
                          const std::map<std::string, SourceSettingsRecord>& source_settings);

/// Adds --jobs (the local rig's worker threads).
void add_jobs_option(CLI::App& app, CampaignOptions& options);

/// Runs the campaign on `options.jobs` threads, writes the run folder and
/// returns what it wrote (the same bytes for any number of threads).
CampaignOutcome run_local_campaign(const CampaignOptions& options);

}  // namespace hydestoc
