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

template <typename T>
Setter field(T CampaignOptions::*member) {
  return [member](CampaignOptions& o, const py::handle& value) { o.*member = value.cast<T>(); };
}

Setter path_field(std::filesystem::path CampaignOptions::*member) {
  return [member](CampaignOptions& o, const py::handle& value) { o.*member = py_str(value); };
}

std::map<std::string, Setter> make_setters() {
  std::map<std::string, Setter> table{
      {"controller", field(&CampaignOptions::controller)},
      {"scenario", field(&CampaignOptions::scenario)},
      {"episodes", field(&CampaignOptions::episodes)},
      {"first_episode", field(&CampaignOptions::first_episode)},
      {"seed", field(&CampaignOptions::seed)},
      {"h_switch", field(&CampaignOptions::h_switch_m)},
      {"tvc", field(&CampaignOptions::tvc)},
      {"latch", field(&CampaignOptions::latch)},
      {"blend_steps", field(&CampaignOptions::blend_steps)},
      {"side_modulation", field(&CampaignOptions::side_modulation)},
      {"wind", field(&CampaignOptions::wind)},
      {"vehicle", path_field(&CampaignOptions::vehicle_file)},
      {"scenarios", path_field(&CampaignOptions::scenarios_file)},
      {"gains", path_field(&CampaignOptions::gains_file)},
      {"switch_at", field(&CampaignOptions::switch_at)},
      {"jobs", field(&CampaignOptions::jobs)},
  };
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
      std::vector<std::string> names;
      for (const auto& [known, unused] : setters())
        names.push_back(known);
      throw InputError(fmt::format("{}: unknown argument '{}' (expected one of {})", what, name,
                                   fmt::join(names, ", ")));
    }
    try {
      setter->second(o, value);
    } catch (const py::cast_error&) {
      throw InputError(fmt::format("{}: argument '{}' has the wrong type ({})", what, name,
                                   py::str(py::type::of(value)).cast<std::string>()));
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
