#pragma once

// The guidance sources as both rigs drive them: a named law with a reset
// for each episode and a command for each measurement (none when it has no
// usable one: the arbiter falls back). make_guidance_sources() is the one
// registry from source name to law; a DDS guidance node serves one of them.

#include <functional>
#include <map>
#include <optional>
#include <string>

#include "components/ddpg/policy.h"
#include "components/mpc/mpc_config.h"
#include "components/pid/pid.h"
#include "sim/signals.h"
#include "sim/vehicle_config.h"

namespace hydestoc {

struct GuidanceSource {
  std::function<void()> reset;
  std::function<std::optional<ActuatorCommand>(const Measurement&)> command;
};

GuidanceSource pid_source(const PidGains& gains, const VehicleConfig& vehicle);
GuidanceSource policy_source(const Policy& policy);
GuidanceSource mpc_source(const MpcConfig& config, const VehicleConfig& vehicle);

struct RigSetup;
/// The sources `setup` has, by name: pid always, ddpg with a policy, mpc
/// with an MPC configuration.
std::map<std::string, GuidanceSource> make_guidance_sources(const RigSetup& setup);

}  // namespace hydestoc
