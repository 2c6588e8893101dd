#include "components/rig/guidance_source.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <memory>

#include "components/arbiter/guidance_rule.h"
#include "components/ddpg/held_policy.h"
#include "components/mpc/mpc_guidance.h"
#include "components/rig/local_rig.h"
#include "sim/base/input_error.h"

namespace hydestoc {
namespace {

SourceMaker mpc_source_maker(const MpcConfig& config, const VehicleConfig& vehicle) {
  return [config, vehicle] {
    auto mpc = std::make_shared<MpcGuidance>(config, vehicle);
    return GuidanceSource{[mpc] { mpc->reset(); },
                          [mpc](const Measurement& m) { return mpc->command(m); }};
  };
}

}  // namespace

const std::vector<SourceKind>& guidance_source_kinds() {
  static const std::vector<SourceKind> kinds{
      {kDdpgSource, "--policy", "DDPG policy file", "", "the DDPG policy",
       "DDPG guidance from a trained policy, each lockstep step.",
       [](const std::filesystem::path& file, const VehicleConfig& vehicle) {
         return policy_source_maker(load_policy(file), vehicle);
       }},
      {"mpc", "--mpc", "MPC settings file (default: the shipped mpc.yaml)", "mpc.yaml",
       "the MPC settings", "MPC guidance (Ceres, receding horizon), each lockstep step.",
       [](const std::filesystem::path& file, const VehicleConfig& vehicle) {
         return mpc_source_maker(load_mpc_config(file), vehicle);
       }},
  };
  return kinds;
}

std::vector<std::string> guidance_source_names() {
  std::vector<std::string> names{kPidSource};
  for (const SourceKind& kind : guidance_source_kinds())
    names.push_back(kind.name);
  return names;
}

std::set<std::string> all_source_names() {
  const std::vector<std::string> names = guidance_source_names();
  return {names.begin(), names.end()};
}

const SourceKind& guidance_source_kind(const std::string& name, const std::string& what) {
  for (const SourceKind& kind : guidance_source_kinds()) {
    if (kind.name == name)
      return kind;
  }
  throw InputError(fmt::format("{}: unknown guidance source '{}' (expected one of {})", what, name,
                               fmt::join(guidance_source_names(), ", ")));
}

GuidanceSource pid_source(const PidGains& gains, const VehicleConfig& vehicle) {
  auto pid = std::make_shared<Pid>(gains, vehicle.leg_foot_m);
  return {
      [pid] { pid->reset(); },
      [pid](const Measurement& m) -> std::optional<ActuatorCommand> { return pid->command(m); }};
}

SourceMaker policy_source_maker(const Policy& policy, const VehicleConfig& vehicle) {
  return [policy, vehicle] {
    auto p = std::make_shared<HeldPolicy>(policy, vehicle);
    return GuidanceSource{
        [p] { p->reset(); },
        [p](const Measurement& m) -> std::optional<ActuatorCommand> { return p->command(m); }};
  };
}

std::map<std::string, GuidanceSource> make_guidance_sources(const RigSetup& setup) {
  std::map<std::string, GuidanceSource> sources;
  sources.emplace(kPidSource, pid_source(setup.gains, setup.vehicle));
  for (const auto& [name, make] : setup.sources)
    sources.emplace(name, make());
  return sources;
}

}  // namespace hydestoc
