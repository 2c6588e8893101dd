#pragma once

// What every fuzz target asks of a conversion: it converts, or it refuses
// with InputError; anything else escapes to libFuzzer as a finding.

#include "sim/base/input_error.h"

namespace hydestoc::fuzz {

template <typename F>
void refused_or_done(F&& convert) {
  try {
    convert();
  } catch (const hydestoc::InputError&) {
    // A refusal: what bad input must get.
  }
}

}  // namespace hydestoc::fuzz
