#pragma once

// The body of every guidance node (PID, DDPG, MPC, ...): Measurement(k) ->
// GuidanceCommand(k) of its source, every step, selected or not; a step the
// source has no command for is sent as not valid (the arbiter falls back).
// And the whole main of a registry source's node (hydestoc-ddpg,
// hydestoc-mpc, ...).

#include <string>

#include "components/bus/node_runtime.h"
#include "components/bus/node_setup.h"
#include "components/guidance/guidance_source.h"

namespace hydestoc::bus {

/// Runs a guidance member serving `source` with `law`; returns the exit status.
int run_guidance_node(const NodeConfig& config, NodeRuntime& node, const std::string& source,
                      GuidanceSource law);

/// The main of the node hydestoc-KIND of a registry source:
///   hydestoc-KIND [SETTINGS_FLAG FILE] [--source NAME]
/// its settings file is the kind's flag (required where the kind ships no
/// default); it serves the source `kind.name` unless --source names another.
int run_source_node(int argc, char** argv, const SourceKind& kind);

}  // namespace hydestoc::bus
