// libFuzzer target for the policy file parser. A mutated file almost never
// passes the checksum, so the input's checksum is made right first (when it
// is a JSON object): the fuzzer reaches every field's validation. Any input
// either loads or is refused with InputError; anything else is a finding.

#include <fmt/format.h>

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "components/ddpg/policy.h"
#include "sim/base/fnv.h"
#include "sim/base/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  nlohmann::ordered_json j =
      nlohmann::ordered_json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_object()) {
    j.erase("checksum_fnv1a64");
    const std::string body = j.dump();
    j["checksum_fnv1a64"] = fmt::format("{:016x}", hydestoc::fnv1a64(body));
    text = j.dump(1);
  }
  try {
    hydestoc::parse_policy(text, "fuzz input");
  } catch (const hydestoc::InputError&) {
    // A refusal, naming the field: what bad input must get.
  }
  return 0;
}
