// libFuzzer target for the wire conversion: the input's bytes become the
// samples a node takes (an episode start, a live change, an episode result,
// a state and a measurement), shaped as samples off the wire are (every
// bounded string ended, every IDL boolean 0 or 1: what Cyclone's CDR reader
// delivers), and go through the conversions and parses the nodes apply to
// them. Each either converts or is refused with InputError;
// anything else is a finding.

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "components/guidance/guidance_rule.h"
#include "components/bus/convert.h"
#include "tests/fuzz/refused_or_done.h"

namespace {

/// Fills `sample` from the next bytes (zeros past the end).
template <typename T>
T next_sample(const std::uint8_t*& data, std::size_t& size) {
  T sample{};
  const std::size_t n = std::min(size, sizeof(T));
  std::memcpy(&sample, data, n);
  data += n;
  size -= n;
  return sample;
}

template <std::size_t N>
void terminate(char (&text)[N]) {
  text[N - 1] = '\0';
}

/// An IDL boolean is 0 or 1 on the wire: keep the byte's low bit.
void boolean(bool& flag) {
  unsigned char byte = 0;
  std::memcpy(&byte, &flag, 1);
  flag = (byte & 1) != 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hydestoc;
  using fuzz::refused_or_done;
  auto start = next_sample<hydestoc_msg_EpisodeStart>(data, size);
  terminate(start.scenario);
  terminate(start.wind);
  terminate(start.rule);
  boolean(start.tvc);
  boolean(start.latch);
  refused_or_done([&] { parse_rule(start.rule, "the episode start's rule"); });

  auto control = next_sample<hydestoc_msg_Control>(data, size);
  terminate(control.change.rule);
  for (bool* flag : {&control.change.set_h_switch, &control.change.set_tvc, &control.change.tvc,
                     &control.every_episode})
    boolean(*flag);
  refused_or_done([&] { bus::from_msg(control.change); });

  auto result = next_sample<hydestoc_msg_EpisodeResult>(data, size);
  terminate(result.reason);
  boolean(result.touched_down);
  refused_or_done([&] { bus::from_msg(result); });

  auto state = next_sample<hydestoc_msg_VehicleState>(data, size);
  for (bool* flag : {&state.foot_contact_left, &state.foot_contact_right, &state.done})
    boolean(*flag);
  bus::from_msg(state);
  auto measurement = next_sample<hydestoc_msg_Measurement>(data, size);
  for (bool* flag : {&measurement.foot_contact_left, &measurement.foot_contact_right})
    boolean(*flag);
  bus::from_msg(measurement);
  return 0;
}
