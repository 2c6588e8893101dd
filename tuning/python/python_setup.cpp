#include "tuning/python/python_setup.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <functional>
#include <map>

#include "components/arbiter/arbiter.h"
#include "components/mpc/mpc_config.h"
#include "sim/base/input_error.h"

namespace py = pybind11;

namespace hydestoc {
namespace {

template <typename T>
std::function<void(CampaignOptions&, const py::handle&)> field(T CampaignOptions::*member) {
  return [member](CampaignOptions& o, const py::handle& value) { o.*member = value.cast<T>(); };
}

std::function<void(CampaignOptions&, const py::handle&)> path_field(
    std::filesystem::path CampaignOptions::*member) {
  return [member](CampaignOptions& o, const py::handle& value) {
    o.*member = py::str(value).cast<std::string>();  // str or os.PathLike
  };
}

const std::map<std::string, std::function<void(CampaignOptions&, const py::handle&)>>& setters() {
  static const std::map<std::string, std::function<void(CampaignOptions&, const py::handle&)>>
      table{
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
          {"policy", path_field(&CampaignOptions::policy_file)},
          {"mpc", path_field(&CampaignOptions::mpc_file)},
          {"switch_at", field(&CampaignOptions::switch_at)},
          {"jobs", field(&CampaignOptions::jobs)},
      };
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
  // Without a policy the DDPG source is the caller's: its sources are then
  // not all here, and the MPC's settings are loaded as the rig would.
  const bool caller_flies_ddpg = options.policy_file.empty();
  RigSetup setup = make_rig_setup(options, !caller_flies_ddpg);
  if (caller_flies_ddpg && !setup.mpc && needed_sources(setup).count(kMpcSource))
    setup.mpc = load_mpc_config(or_shipped(options.mpc_file, "mpc.yaml"));
  return setup;
}

}  // namespace hydestoc
