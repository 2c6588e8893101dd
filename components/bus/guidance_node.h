#pragma once

// The body of every guidance node (PID, DDPG, ...): Measurement(k) ->
// GuidanceCommand(k) of its source, every step, selected or not.

#include <functional>
#include <string>

#include "components/bus/node_runtime.h"
#include "components/bus/node_setup.h"
#include "sim/signals.h"

namespace hydestoc::bus {

struct GuidanceLaw {
  std::function<void()> reset;                                 ///< a new episode
  std::function<ActuatorCommand(const Measurement&)> command;  ///< one step
};

/// Runs a guidance member serving `source` with `law`; returns the exit status.
int run_guidance_node(const NodeConfig& config, NodeRuntime& node, const std::string& source,
                      GuidanceLaw law);

}  // namespace hydestoc::bus
