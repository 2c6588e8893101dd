#pragma once

// The descent law as a guidance source: its entry in the registry.

#include "components/guidance/guidance_source.h"

namespace hydestoc {

/// "descent": its settings file is --descent, with no shipped default.
SourceKind descent_source_kind();

}  // namespace hydestoc
