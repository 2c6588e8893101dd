#include "tuning/python/python_setup.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <functional>
#include <map>
#include <stdexcept>

#include "components/arbiter/arbiter.h"
#include "components/guidance/guidance_source.h"
#include "sim/base/input_error.h"

namespace py = pybind11;

namespace hydestoc {
namespace {

using Setter = std::function<void(CampaignOptions&, const py::handle&)>;

std::string py_str(const py::handle& value) {
  return py::str(value).cast<std::string>();  // str or os.PathLike
}

/// A number out of the option's range is refused as the flag and the file
/// refuse it.
template <typename T>
T in_range(const CampaignOption& option, T value) {
  if (static_cast<double>(value) < option.min || static_cast<double>(value) > option.max) {
    throw InputError(fmt::format("argument '{}': expected a number in {}, got {}", option.key,
                                 range_text(option), value));
  }
  return value;
}

Setter setter_of(const CampaignOption& option) {
  return std::visit(
      [&option](auto member) -> Setter {
        using Member = decltype(member);
        return [&option, member](CampaignOptions& o, const py::handle& value) {
          if constexpr (std::is_same_v<Member, StepChanges>) {
            o.*member.member = value.cast<std::vector<std::string>>();
          } else if constexpr (std::is_same_v<Member, std::filesystem::path CampaignOptions::*>) {
            o.*member = py_str(value);  // str or os.PathLike
          } else {
            using Value = std::remove_reference_t<decltype(o.*member)>;
            if constexpr (std::is_arithmetic_v<Value> && !std::is_same_v<Value, bool>)
              o.*member = in_range(option, value.cast<Value>());
            else
              o.*member = value.cast<Value>();
          }
        };
      },
      option.member);
}

std::map<std::string, Setter> make_setters() {
  std::map<std::string, Setter> table;
  for (const CampaignOption& option : campaign_option_table()) {
    if (!option.reach.python)
      continue;
    table.emplace(option.key, setter_of(option));
    for (const std::string& old_key : option.old_keys)
      table.emplace(old_key, setter_of(option));
  }
  // Each source's settings file, named as its flag: policy=, mpc=, ...
  for (const SourceKind& kind : guidance_source_kinds()) {
    std::string keyword = kind.settings_flag.substr(2);
    std::replace(keyword.begin(), keyword.end(), '-', '_');
    const auto setter = [name = kind.name](CampaignOptions& o, const py::handle& value) {
      o.settings_files[name] = py_str(value);
    };
    if (!table.emplace(keyword, setter).second)
      throw std::logic_error("the source registry's " + kind.settings_flag +
                             " is another option's keyword");
  }
  return table;
}

/// The keywords a refusal lists: the current spellings only.
std::vector<std::string> current_keywords(const std::map<std::string, Setter>& table) {
  std::vector<std::string> names;
  for (const auto& [name, unused] : table) {
    const bool old = std::any_of(
        campaign_option_table().begin(), campaign_option_table().end(), [&](const auto& option) {
          return std::find(option.old_keys.begin(), option.old_keys.end(), name) !=
                 option.old_keys.end();
        });
    if (!old)
      names.push_back(name);
  }
  return names;
}

const std::map<std::string, Setter>& setters() {
  static const std::map<std::string, Setter> table = make_setters();
  return table;
}

}  // namespace

CampaignOptions options_from(const py::kwargs& kwargs, const std::string& what) {
  CampaignOptions o;
  o.out = "unused";
  for (const auto& [key, value] : kwargs) {
    const std::string name = key.cast<std::string>();
    const auto setter = setters().find(name);
    if (setter == setters().end()) {
      throw InputError(fmt::format("{}: unknown argument '{}' (expected one of {})", what, name,
                                   fmt::join(current_keywords(setters()), ", ")));
    }
    try {
      setter->second(o, value);
    } catch (const InputError& e) {
      throw InputError(fmt::format("{}: {}", what, e.what()));
    } catch (const py::cast_error&) {
      throw InputError(fmt::format("{}: argument '{}' has the wrong type ({})", what, name,
                                   py::str(py::type::of(value)).cast<std::string>()));
    }
  }
  for (const CampaignOption& option : campaign_option_table()) {
    for (const std::string& old_key : option.old_keys) {
      if (kwargs.contains(option.key) && kwargs.contains(old_key))
        throw InputError(fmt::format("{}: arguments '{}' and '{}' are one option: give it once",
                                     what, option.key, old_key));
    }
  }
  return o;
}

RigSetup rig_setup_from(const CampaignOptions& options) {
  // Without a policy the DDPG source is the caller's; every other source is
  // made as the rig would.
  const bool caller_flies_ddpg = settings_file(options, kDdpgSource).empty();
  return make_rig_setup(
      options, caller_flies_ddpg ? std::set<std::string>{kDdpgSource} : std::set<std::string>{});
}

}  // namespace hydestoc
