#pragma once

// A guidance law as a source of commands, as both rigs and every guidance
// node drive one: a reset for each episode and a command for each
// measurement (none when it has no usable one: the arbiter falls back).
// And the registry of the source kinds besides the rig's PID: each law's
// folder gives its kind (components/<law>/<law>_source.h), and the build
// lists the laws (hydestoc_guidance_sources, components/CMakeLists.txt),
// so that the campaign options, both rigs, the trainer, the Python module
// and every DDS guidance node know a law from its entry alone.

#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "sim/signals.h"
#include "sim/vehicle_config.h"

namespace hydestoc {

struct GuidanceSource {
  std::function<void()> reset;
  std::function<std::optional<ActuatorCommand>(const Measurement&)> command;
};

/// Makes a fresh source, with state of its own, for each rig that flies it;
/// the settings are loaded once, when the maker is.
using SourceMaker = std::function<GuidanceSource()>;

/// A guidance source other than the rig's PID (which every rig has, from its
/// --gains: the fallback of last resort).
struct SourceKind {
  std::string name;           ///< as rules name it: "ddpg", "mpc"
  std::string settings_flag;  ///< "--policy", "--mpc"
  std::string settings_help;  ///< the flag's help text: "DDPG policy file"
  std::string shipped_file;   ///< under config/, used without the flag; empty: the flag is needed
  std::string settings_what;  ///< what the file is, for a refusal: "the DDPG policy"
  std::string node_help;      ///< what its DDS node, hydestoc-NAME, does
  /// Loads and checks the settings file (InputError naming it).
  std::function<SourceMaker(const std::filesystem::path& file, const VehicleConfig& vehicle)> load;
};

/// Every source kind of this build, in the order of its list of laws (the
/// definition is generated from that list).
const std::vector<SourceKind>& guidance_source_kinds();
/// Every source a rig can have: pid, then each kind's, in the registry's order.
std::vector<std::string> guidance_source_names();
/// The same as a set: the flown_elsewhere of a rig whose sources are all
/// other processes.
std::set<std::string> all_source_names();
/// The kind named `name`; an unknown one is refused naming `what` and the
/// sources there are.
const SourceKind& guidance_source_kind(const std::string& name, const std::string& what);

}  // namespace hydestoc
