#pragma once

// A guidance law as a source of commands, as both rigs and every guidance
// node drive one: a reset for each episode and a command for each
// measurement (none when it has no usable one: the arbiter falls back).
// The laws themselves and their registry are the rig's
// (components/rig/guidance_source.h).

#include <functional>
#include <optional>

#include "sim/signals.h"

namespace hydestoc {

struct GuidanceSource {
  std::function<void()> reset;
  std::function<std::optional<ActuatorCommand>(const Measurement&)> command;
};

}  // namespace hydestoc
