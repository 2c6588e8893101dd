#pragma once

// The stepped samples of a recording decoded against the IDL (lander.idl),
// field by field with CdrReader, into the types the nodes write. `what`
// names the sample in a refusal.

#include <cstdint>
#include <span>
#include <string>

#include "lander.h"

namespace hydestoc::record {

using WireBytes = std::span<const std::uint8_t>;

hydestoc_msg_VehicleState decode_vehicle_state(WireBytes bytes, const std::string& what);
hydestoc_msg_Measurement decode_measurement(WireBytes bytes, const std::string& what);
hydestoc_msg_WindForce decode_wind_force(WireBytes bytes, const std::string& what);
hydestoc_msg_GuidanceCommand decode_guidance_command(WireBytes bytes, const std::string& what);
hydestoc_msg_ActuatorCommand decode_actuator_command(WireBytes bytes, const std::string& what);

}  // namespace hydestoc::record
