#pragma once

// What a campaign is asked to fly, and the one table of its options from
// which every way of asking is made: the command line (--KEY, with '-' for
// '_'), the campaign file (KEY: value), the Python keywords (KEY=value) and
// the record of the request in campaign.json. An option renamed keeps its
// old spellings in the table, so old commands, files and scripts still read.

#include <CLI/CLI.hpp>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <variant>
#include <vector>

namespace hydestoc {

/// What the user asks for.
struct CampaignOptions {
  std::string rule = "pid";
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
  /// A hold campaign's drops.csv, flown without the commands it lists.
  std::filesystem::path drops;
  /// What asked for the campaign (recorded_command(), or the Python call),
  /// for the record in campaign.json.
  std::string command;
};

/// Which tools take an option: every campaign tool takes the guidance
/// options (the arbiter's among them), a campaign runner the campaign's,
/// the local rig its workers.
enum class OptionGroup { kArbiter, kGuidance, kCampaign, kWorkers };

/// Where an option may be given besides the command line, and whether
/// campaign.json records it.
struct OptionReach {
  bool file = false;
  bool python = false;
  bool record = false;
};

/// The live changes at steps (switch_at): STEP:CHANGE on the command line
/// and in Python, a map of step to change in a campaign file.
struct StepChanges {
  std::vector<std::string> CampaignOptions::*member;
};

using OptionMember = std::variant<std::string CampaignOptions::*, std::uint64_t CampaignOptions::*,
                                  double CampaignOptions::*, bool CampaignOptions::*,
                                  int CampaignOptions::*, std::filesystem::path CampaignOptions::*,
                                  std::vector<std::uint64_t> CampaignOptions::*, StepChanges>;

struct CampaignOption {
  std::string key;
  std::string help;
  OptionGroup group;
  OptionMember member;
  OptionReach reach{};
  /// Numbers: the values accepted.
  double min = std::numeric_limits<double>::lowest();
  double max = std::numeric_limits<double>::max();
  /// Text: the values a campaign file may give (empty: any).
  std::vector<std::string> choices{};
  /// Earlier spellings of the key, still read everywhere the key is.
  std::vector<std::string> old_keys{};
  bool required = false;
};

/// Every campaign option, in the order campaign.json records them.
const std::vector<CampaignOption>& campaign_option_table();

/// The options campaign.json records, under their keys, in the table's order.
nlohmann::ordered_json recorded_options(const CampaignOptions& options);

/// The values a number option accepts, "[MIN, MAX]".
std::string range_text(const CampaignOption& option);

/// A key's flag: "--" and the key with '-' for '_'.
std::string flag_of(const std::string& key);
/// Whether the command line gave `option` (under its key or an old one).
bool given_on_command_line(const CLI::App& app, const CampaignOption& option);

/// Adds the options of `groups` to `app` (each old spelling as a hidden
/// flag that the new one excludes), and with kGuidance each guidance
/// source's settings flag (--policy, --mpc, ...).
void add_options(CLI::App& app, CampaignOptions& options,
                 std::initializer_list<OptionGroup> groups);
/// The arbiter's engineering switches: --latch, --blend-steps and
/// --side-modulation.
void add_arbiter_options(CLI::App& app, CampaignOptions& options);
/// How the vehicle is guided: --rule, --h-switch-m, --tvc, the arbiter's
/// switches and each guidance source's settings flag.
void add_guidance_options(CLI::App& app, CampaignOptions& options);
/// The guidance options and the campaign's: --scenario, --episodes,
/// --first-episode, --seed, --wind, --vehicle, --scenarios, --gains,
/// --switch-at, --trajectories, --out and --replace.
void add_campaign_options(CLI::App& app, CampaignOptions& options);
/// --jobs (the local rig's worker threads).
void add_jobs_option(CLI::App& app, CampaignOptions& options);

}  // namespace hydestoc
