#pragma once

// The guidance laws as sources (components/arbiter/guidance_law.h) and their
// registry, the one place that knows each source: its name, the flag of its
// settings file and the file's shipped default, and how to make it. The
// campaign options, both rigs, the trainer, the Python module and every DDS
// guidance node take a source's flag and law from here, so adding a law adds
// an entry here and nothing to them.

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "components/arbiter/guidance_law.h"
#include "components/ddpg/policy.h"
#include "components/pid/pid.h"
#include "sim/vehicle_config.h"

namespace hydestoc {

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

/// What a source was made from, for the record (campaign.json).
struct SourceSettingsRecord {
  std::string file;  ///< as given, or the shipped file's name
  bool shipped = false;
  std::uint64_t digest = 0;  ///< FNV-1a 64 of the bytes loaded
};

/// Every source kind, by name.
const std::vector<SourceKind>& guidance_source_kinds();
/// Every source a rig can have: pid, then each kind's, in the registry's order.
std::vector<std::string> guidance_source_names();
/// The same as a set: the flown_elsewhere of a rig whose sources are all
/// other processes (make_rig_setup(), campaign.h).
std::set<std::string> all_source_names();
/// The kind named `name`; an unknown one is refused naming `what` and the
/// sources there are.
const SourceKind& guidance_source_kind(const std::string& name, const std::string& what);

GuidanceSource pid_source(const PidGains& gains, const VehicleConfig& vehicle);
/// The DDPG source of a policy held in memory (the trainer's, the GA's).
SourceMaker policy_source_maker(const Policy& policy, const VehicleConfig& vehicle);

struct RigSetup;
/// The sources `setup` has, by name: pid always, and one of each maker.
std::map<std::string, GuidanceSource> make_guidance_sources(const RigSetup& setup);

}  // namespace hydestoc
