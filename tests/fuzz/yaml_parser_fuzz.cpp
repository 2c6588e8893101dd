// libFuzzer target for one YAML file parser (which one: the
// HYDESTOC_FUZZ_PARSER definition, tests/fuzz/CMakeLists.txt). Any input
// either parses or is refused with the suite's InputError; anything else
// (another exception, a crash, undefined behaviour under ASan/UBSan) is a
// finding.

#include <cstddef>
#include <cstdint>
#include <string>

#include "components/ddpg/reward_shaping.h"
#include "components/mpc/mpc_config.h"
#include "components/pid/pid.h"
#include "sim/base/config_reader.h"
#include "sim/base/input_error.h"
#include "sim/scenario.h"
#include "sim/vehicle_config.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const hydestoc::ConfigNode root = hydestoc::ConfigNode::load_string(text, "fuzz input");
    HYDESTOC_FUZZ_PARSER(root);
  } catch (const hydestoc::InputError&) {
    // A refusal, naming the field: what bad input must get.
  }
  return 0;
}
