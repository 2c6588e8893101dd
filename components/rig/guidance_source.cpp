#include "components/rig/guidance_source.h"

#include <memory>

#include "components/arbiter/guidance_rule.h"
#include "components/mpc/mpc_guidance.h"
#include "components/rig/local_rig.h"

namespace hydestoc {

GuidanceSource pid_source(const PidGains& gains, const VehicleConfig& vehicle) {
  auto pid = std::make_shared<Pid>(gains, vehicle.leg_foot_m);
  return {
      [pid] { pid->reset(); },
      [pid](const Measurement& m) -> std::optional<ActuatorCommand> { return pid->command(m); }};
}

GuidanceSource policy_source(const Policy& policy) {
  auto p = std::make_shared<Policy>(policy);
  return {[] {},
          [p](const Measurement& m) -> std::optional<ActuatorCommand> { return p->command(m); }};
}

GuidanceSource mpc_source(const MpcConfig& config, const VehicleConfig& vehicle) {
  auto mpc = std::make_shared<MpcGuidance>(config, vehicle);
  return {[mpc] { mpc->reset(); }, [mpc](const Measurement& m) { return mpc->command(m); }};
}

std::map<std::string, GuidanceSource> make_guidance_sources(const RigSetup& setup) {
  std::map<std::string, GuidanceSource> sources;
  sources.emplace(kPidSource, pid_source(setup.gains, setup.vehicle));
  if (setup.policy)
    sources.emplace(kDdpgSource, policy_source(*setup.policy));
  if (setup.mpc)
    sources.emplace(kMpcSource, mpc_source(*setup.mpc, setup.vehicle));
  return sources;
}

}  // namespace hydestoc
