// libFuzzer target for reading a recording back: the input's bytes are one
// recorded sample, decoded against the IDL as each stepped type
// (wire_decode.h) and converted as the trajectory replay converts them.
// Each either decodes or is refused with InputError; anything else is a
// finding.

#include <cstddef>
#include <cstdint>

#include "components/bus/convert.h"
#include "components/record/wire_decode.h"
#include "tests/fuzz/refused_or_done.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hydestoc;
  using fuzz::refused_or_done;
  const record::WireBytes bytes(data, size);
  refused_or_done([&] { bus::from_msg(record::decode_vehicle_state(bytes, "state")); });
  refused_or_done([&] { bus::from_msg(record::decode_measurement(bytes, "measurement")); });
  refused_or_done([&] { record::decode_wind_force(bytes, "wind"); });
  refused_or_done([&] { record::decode_guidance_command(bytes, "guidance"); });
  refused_or_done([&] { record::decode_actuator_command(bytes, "command"); });
  return 0;
}
