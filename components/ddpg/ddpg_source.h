#pragma once

// DDPG guidance as a source: a trained policy flown through HeldPolicy (its
// action schedule and engine pulses), and its entry in the registry.

#include "components/ddpg/policy.h"
#include "components/guidance/guidance_source.h"
#include "sim/vehicle_config.h"

namespace hydestoc {

/// The DDPG source of a policy held in memory (the trainer's, the GA's).
SourceMaker policy_source_maker(const Policy& policy, const VehicleConfig& vehicle);

/// "ddpg": its settings are a policy file (--policy), with no shipped default.
SourceKind ddpg_source_kind();

}  // namespace hydestoc
