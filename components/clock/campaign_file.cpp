#include "components/clock/campaign_file.h"

#include <fmt/format.h>

#include <string>
#include <utility>
#include <vector>

#include "sim/base/config_reader.h"
#include "sim/base/input_error.h"

namespace hydestoc {
namespace {

/// The key `option` is given under in the file (its own or an old
/// spelling); empty: none. Refuses it given under two.
std::string key_in(const ConfigNode& root, const CampaignOption& option) {
  std::string found;
  std::vector<std::string> keys = option.old_keys;
  keys.insert(keys.begin(), option.key);
  for (const std::string& key : keys) {
    if (!root.has(key))
      continue;
    if (!found.empty()) {
      throw InputError(
          fmt::format("{}: {} and {} are one option: give it once", root.origin(), found, key));
    }
    found = key;
  }
  return found;
}

void read_option(const ConfigNode& root, const std::string& key, const CampaignOption& option,
                 CampaignOptions& o) {
  std::visit(
      [&](auto member) {
        using Member = decltype(member);
        if constexpr (std::is_same_v<Member, StepChanges>) {
          const ConfigNode changes = root.child(key);
          for (const std::string& step : changes.keys())
            (o.*member.member).push_back(step + ":" + changes.text(step));
        } else if constexpr (std::is_same_v<Member, std::string CampaignOptions::*>) {
          o.*member = option.choices.empty() ? root.text(key) : root.choice(key, option.choices);
        } else if constexpr (std::is_same_v<Member, double CampaignOptions::*>) {
          o.*member = root.number(key, option.min, option.max);
        } else if constexpr (std::is_same_v<Member, bool CampaignOptions::*>) {
          o.*member = root.boolean(key);
        } else if constexpr (std::is_same_v<Member, std::uint64_t CampaignOptions::*> ||
                             std::is_same_v<Member, int CampaignOptions::*>) {
          using Value = std::remove_reference_t<decltype(o.*member)>;
          o.*member = static_cast<Value>(root.integer(key, static_cast<long long>(option.min),
                                                      static_cast<long long>(option.max)));
        } else {
          throw std::logic_error("campaign option " + option.key + " is not a file's");
        }
      },
      option.member);
}

}  // namespace

void apply_campaign_file(const std::filesystem::path& file, const CLI::App& app,
                         CampaignOptions& o) {
  const ConfigNode root = ConfigNode::load_file(file);
  std::vector<std::pair<std::string, std::string>> taken;  // (field, the flag it stands for)
  for (const CampaignOption& option : campaign_option_table()) {
    if (!option.reach.file)
      continue;
    const std::string key = key_in(root, option);
    if (key.empty())
      continue;
    if (given_on_command_line(app, option)) {
      CampaignOptions unused;  // the flag wins; the field is still checked
      read_option(root, key, option, unused);
      continue;
    }
    read_option(root, key, option, o);
    taken.emplace_back(key, flag_of(option.key));
  }
  root.check_no_unknown_keys();
  // The file's values are checked here, so that a refusal names the file
  // and its field rather than the flag the field stands for.
  try {
    make_rig_setup(o, all_source_names());
  } catch (const InputError& e) {
    const std::string message = e.what();
    for (const auto& [key, flag] : taken) {
      if (message.starts_with(flag + ":") || message.starts_with(flag + " "))
        throw InputError(fmt::format("{}: {}{}", file.string(), key, message.substr(flag.size())));
    }
    throw;
  }
}

}  // namespace hydestoc
