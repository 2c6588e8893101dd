#pragma once

// The body of every guidance node (PID, DDPG, MPC, ...): Measurement(k) ->
// GuidanceCommand(k) of its source, every step, selected or not; a step the
// source has no command for is sent as not valid (the arbiter falls back).

#include <string>

#include "components/arbiter/guidance_law.h"
#include "components/bus/node_runtime.h"
#include "components/bus/node_setup.h"

namespace hydestoc::bus {

/// Runs a guidance member serving `source` with `law`; returns the exit status.
int run_guidance_node(const NodeConfig& config, NodeRuntime& node, const std::string& source,
                      GuidanceSource law);

}  // namespace hydestoc::bus
