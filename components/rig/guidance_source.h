#pragma once

// The guidance laws as sources (components/arbiter/guidance_law.h) and
// make_guidance_sources(), the one registry from source name to law; a DDS
// guidance node serves one of them.

#include <map>
#include <string>

#include "components/arbiter/guidance_law.h"
#include "components/ddpg/policy.h"
#include "components/mpc/mpc_config.h"
#include "components/pid/pid.h"
#include "sim/signals.h"
#include "sim/vehicle_config.h"

namespace hydestoc {

GuidanceSource pid_source(const PidGains& gains, const VehicleConfig& vehicle);
GuidanceSource policy_source(const Policy& policy);
GuidanceSource mpc_source(const MpcConfig& config, const VehicleConfig& vehicle);

struct RigSetup;
/// The sources `setup` has, by name: pid always, ddpg with a policy, mpc
/// with an MPC configuration.
std::map<std::string, GuidanceSource> make_guidance_sources(const RigSetup& setup);

}  // namespace hydestoc
