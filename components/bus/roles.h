#pragma once

// The roles of a rig's members (docs/architecture.md, "The lockstep protocol"): one member each,
// and any number of guidance sources.

namespace hydestoc::bus {

inline constexpr const char* kDynamicsRole = "dynamics";
inline constexpr const char* kSensorRole = "sensor";
inline constexpr const char* kWindRole = "wind";
inline constexpr const char* kArbiterRole = "arbiter";
inline constexpr const char* kGuidanceRole = "guidance";

}  // namespace hydestoc::bus
