#pragma once

// The reference PID as a guidance source: the one every rig has, from its
// --gains, and the fallback of last resort.

#include "components/guidance/guidance_source.h"
#include "components/pid/pid.h"
#include "sim/vehicle_config.h"

namespace hydestoc {

GuidanceSource pid_source(const PidGains& gains, const VehicleConfig& vehicle);

}  // namespace hydestoc
