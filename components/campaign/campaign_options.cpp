#include "components/campaign/campaign_options.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>

#include "components/guidance/guidance_source.h"

namespace hydestoc {
namespace {

using O = CampaignOptions;
using G = OptionGroup;

constexpr OptionReach kEverywhere{.file = true, .python = true, .record = true};
constexpr OptionReach kFlagAndPython{.file = false, .python = true, .record = false};
constexpr OptionReach kFlagOnly{};

std::vector<CampaignOption> make_table() {
  const std::string sources = fmt::format("{}", fmt::join(guidance_source_names(), ", "));
  return {
      {.key = "rule",
       .help = fmt::format("guidance rule: a source ({}), hydestoc (ddpg over pid) or UPPER/LOWER "
                           "(e.g. ddpg/mpc: ddpg above --h-switch-m, mpc below)",
                           sources),
       .group = G::kGuidance,
       .member = &O::rule,
       .reach = kEverywhere,
       .old_keys = {"controller"}},
      {.key = "scenario",
       .help = "scenario set of the scenarios file",
       .group = G::kCampaign,
       .member = &O::scenario,
       .reach = kEverywhere},
      {.key = "episodes",
       .help = "number of episodes",
       .group = G::kCampaign,
       .member = &O::episodes,
       .reach = kEverywhere,
       .min = 1,
       .max = 1e7},
      {.key = "first_episode",
       .help =
           "index of the first episode (re-run episode K alone: --first-episode K --episodes 1)",
       .group = G::kCampaign,
       .member = &O::first_episode,
       .reach = kEverywhere,
       .min = 0,
       .max = 0x1p31},
      {.key = "seed",
       .help = "base seed of the campaign",
       .group = G::kCampaign,
       .member = &O::seed,
       .reach = kEverywhere,
       .min = 0,
       .max = 0x1p62},
      {.key = "h_switch_m",
       .help = "switching altitude of an UPPER/LOWER rule, m (lower foot)",
       .group = G::kGuidance,
       .member = &O::h_switch_m,
       .reach = kEverywhere,
       .min = 0,
       .max = 1e4,
       .old_keys = {"h_switch"}},
      {.key = "tvc",
       .help = "thrust vector control: on or off",
       .group = G::kGuidance,
       .member = &O::tvc,
       .reach = kEverywhere,
       .choices = {"on", "off"}},
      {.key = "latch",
       .help = "HYDESTOC: once PID takes over it keeps the vehicle",
       .group = G::kArbiter,
       .member = &O::latch,
       .reach = kEverywhere},
      {.key = "blend_steps",
       .help = "bumpless handover: blend a change of guidance source over N steps (0: none)",
       .group = G::kArbiter,
       .member = &O::blend_steps,
       .reach = kEverywhere,
       .min = 0,
       .max = 600},
      {.key = "side_modulation",
       .help = "side thrusters inside the dead band: off or sigma-delta (pulses whose mean is the "
               "command)",
       .group = G::kArbiter,
       .member = &O::side_modulation,
       .reach = kEverywhere,
       .choices = {"off", "sigma-delta"}},
      {.key = "wind",
       .help = "a wind of the scenarios file, replacing the set's own",
       .group = G::kCampaign,
       .member = &O::wind,
       .reach = kEverywhere},
      {.key = "switch_at",
       .help = "STEP:CHANGE, a live change at a step of every episode (rule=RULE as --rule, "
               "h_switch_m=M, tvc=on|off, joined by '+')",
       .group = G::kCampaign,
       .member = StepChanges{&O::switch_at},
       .reach = kEverywhere},
      {.key = "vehicle",
       .help = "vehicle file (default: the shipped one)",
       .group = G::kCampaign,
       .member = &O::vehicle_file,
       .reach = kFlagAndPython},
      {.key = "scenarios",
       .help = "scenarios file (default: the shipped one)",
       .group = G::kCampaign,
       .member = &O::scenarios_file,
       .reach = kFlagAndPython},
      {.key = "gains",
       .help = "PID gains file (default: the shipped one)",
       .group = G::kCampaign,
       .member = &O::gains_file,
       .reach = kFlagAndPython},
      {.key = "trajectories",
       .help = "episode indices whose per-step trajectories to write",
       .group = G::kCampaign,
       .member = &O::trajectories,
       .reach = kFlagOnly},
      {.key = "out",
       .help = "run folder to write",
       .group = G::kCampaign,
       .member = &O::out,
       .reach = kFlagOnly,
       .required = true},
      {.key = "replace",
       .help = "replace the run folder if it exists",
       .group = G::kCampaign,
       .member = &O::replace,
       .reach = kFlagOnly},
      {.key = "jobs",
       .help = "worker threads over the episodes (the same files for any)",
       .group = G::kWorkers,
       .member = &O::jobs,
       .reach = kFlagAndPython,
       .min = 1,
       .max = 256},
      {.key = "drops",
       .help = "drops.csv of a campaign flown under --overrun hold: fly without the guidance "
               "commands it lists (that campaign's bytes, on the local rig)",
       .group = G::kWorkers,
       .member = &O::drops,
       .reach = kFlagOnly},
  };
}

bool has_range(const CampaignOption& option) {
  return option.min != std::numeric_limits<double>::lowest() ||
         option.max != std::numeric_limits<double>::max();
}

/// A bound as a person writes it: whole numbers without a fraction.
std::string bound_text(double bound) {
  return std::floor(bound) == bound && std::abs(bound) < 0x1p63
             ? fmt::format("{}", static_cast<long long>(bound))
             : fmt::format("{}", bound);
}

/// CLI11 names the flag before the message: "--episodes: expected ...".
CLI::Validator in_range(const CampaignOption& option) {
  const std::string range = range_text(option);
  return CLI::Validator(
      [min = option.min, max = option.max, range](std::string& text) -> std::string {
        double value = 0.0;
        if (CLI::detail::lexical_cast(text, value) && value >= min && value <= max)
          return "";
        return fmt::format("expected a number in {}, got '{}'", range, text);
      },
      "in " + range);
}

template <typename T>
CLI::Option* add_value(CLI::App& app, const std::string& flag, T& value, const std::string& help) {
  if constexpr (std::is_same_v<T, bool>)
    return app.add_flag(flag, value, help);
  else
    return app.add_option(flag, value, help);
}

void add_option(CLI::App& app, CampaignOptions& o, const CampaignOption& option) {
  std::visit(
      [&](auto member) {
        using Member = decltype(member);
        auto& value = [&]() -> auto& {
          if constexpr (std::is_same_v<Member, StepChanges>)
            return o.*member.member;
          else
            return o.*member;
        }
        ();
        CLI::Option* flag = add_value(app, flag_of(option.key), value, option.help);
        if (has_range(option))
          flag->check(in_range(option));
        if (option.required)
          flag->required();
        using Value = std::remove_reference_t<decltype(value)>;
        if constexpr (std::is_same_v<Value, std::vector<std::uint64_t>>)
          flag->delimiter(',');
        if constexpr (!std::is_same_v<Value, bool> && !std::is_same_v<Member, StepChanges>)
          flag->capture_default_str();
        // An old spelling: read, and out of --help.
        for (const std::string& old_key : option.old_keys) {
          CLI::Option* old = add_value(app, flag_of(old_key), value, option.help)->group("");
          if (has_range(option))
            old->check(in_range(option));
        }
      },
      option.member);
}

/// Refuses an option given under its flag and an old spelling (CLI11's own
/// excludes() leaves a hidden option's name out of its message).
void refuse_both_spellings(const CLI::App& app) {
  for (const CampaignOption& option : campaign_option_table()) {
    const CLI::Option* flag = app.get_option_no_throw(flag_of(option.key));
    for (const std::string& old_key : option.old_keys) {
      const CLI::Option* old = app.get_option_no_throw(flag_of(old_key));
      if (flag && old && flag->count() > 0 && old->count() > 0)
        throw CLI::ExcludesError(flag_of(option.key), flag_of(old_key) + " (its old spelling)");
    }
  }
}

}  // namespace

const std::vector<CampaignOption>& campaign_option_table() {
  static const std::vector<CampaignOption> table = make_table();
  return table;
}

nlohmann::ordered_json recorded_options(const CampaignOptions& o) {
  nlohmann::ordered_json record = nlohmann::ordered_json::object();
  for (const CampaignOption& option : campaign_option_table()) {
    if (!option.reach.record)
      continue;
    std::visit(
        [&](auto member) {
          if constexpr (std::is_same_v<decltype(member), StepChanges>)
            record[option.key] = o.*member.member;
          else if constexpr (std::is_same_v<decltype(member), std::filesystem::path O::*>)
            record[option.key] = (o.*member).string();
          else
            record[option.key] = o.*member;
        },
        option.member);
  }
  return record;
}

std::string range_text(const CampaignOption& option) {
  return fmt::format("[{}, {}]", bound_text(option.min), bound_text(option.max));
}

std::string flag_of(const std::string& key) {
  std::string flag = fmt::format("--{}", key);
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

bool given_on_command_line(const CLI::App& app, const CampaignOption& option) {
  if (app.count(flag_of(option.key)) > 0)
    return true;
  return std::any_of(option.old_keys.begin(), option.old_keys.end(),
                     [&](const std::string& old) { return app.count(flag_of(old)) > 0; });
}

void add_options(CLI::App& app, CampaignOptions& o, std::initializer_list<OptionGroup> groups) {
  app.parse_complete_callback([&app] { refuse_both_spellings(app); });
  for (const CampaignOption& option : campaign_option_table()) {
    if (std::find(groups.begin(), groups.end(), option.group) != groups.end())
      add_option(app, o, option);
  }
  if (std::find(groups.begin(), groups.end(), OptionGroup::kGuidance) == groups.end())
    return;
  for (const SourceKind& kind : guidance_source_kinds())
    app.add_option(kind.settings_flag, o.settings_files[kind.name],
                   fmt::format("{} (for rules with {})", kind.settings_help, kind.name));
}

void add_arbiter_options(CLI::App& app, CampaignOptions& o) {
  add_options(app, o, {OptionGroup::kArbiter});
}

void add_guidance_options(CLI::App& app, CampaignOptions& o) {
  add_options(app, o, {OptionGroup::kGuidance, OptionGroup::kArbiter});
}

void add_campaign_options(CLI::App& app, CampaignOptions& o) {
  add_options(app, o, {OptionGroup::kGuidance, OptionGroup::kArbiter, OptionGroup::kCampaign});
}

void add_jobs_option(CLI::App& app, CampaignOptions& o) {
  add_options(app, o, {OptionGroup::kWorkers});
}

}  // namespace hydestoc
