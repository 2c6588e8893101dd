#pragma once

// A Monte Carlo campaign on the local rig: N episodes of a scenario set from
// a base seed under one guidance configuration, written to a run folder
// (episodes.csv, summary.json, summary.txt, campaign.json, and per-step
// trajectories of chosen episodes) that appears complete or not at all.
// Its options (campaign_options.h) are shared with every tool that runs
// campaigns.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "components/campaign/campaign_options.h"
#include "components/campaign/results.h"
#include "components/rig/local_rig.h"
#include "sim/base/config_dir.h"

namespace hydestoc {

/// Loads and validates every file and argument; throws InputError. The
/// sources the rules fly are made from their settings files, but for those
/// in `flown_elsewhere` (the DDS clock's are all other processes; the Python
/// caller may fly ddpg itself): their files are loaded only when given.
RigSetup make_rig_setup(const CampaignOptions& options,
                        const std::set<std::string>& flown_elsewhere = {});

/// The guidance sources the campaign's rules (its rule, its scheduled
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

/// Runs the campaign on `options.jobs` threads, writes the run folder and
/// returns what it wrote (the same bytes for any number of threads).
CampaignOutcome run_local_campaign(const CampaignOptions& options);

}  // namespace hydestoc
