#pragma once

// The MPC as a guidance source: its entry in the registry.

#include "components/guidance/guidance_source.h"

namespace hydestoc {

/// "mpc": its settings are an MPC file (--mpc), the shipped mpc.yaml by default.
SourceKind mpc_source_kind();

}  // namespace hydestoc
