#include "components/arbiter/side_modulation.h"

#include <fmt/format.h>

#include <cmath>

#include "sim/base/input_error.h"

namespace hydestoc {

std::string_view side_modulation_name(SideModulation modulation) {
  return modulation == SideModulation::kSigmaDelta ? "sigma-delta" : "off";
}

SideModulation parse_side_modulation(const std::string& name, const std::string& what) {
  for (SideModulation m : {SideModulation::kOff, SideModulation::kSigmaDelta}) {
    if (name == side_modulation_name(m))
      return m;
  }
  throw InputError(fmt::format("{}: expected off or sigma-delta, got '{}'", what, name));
}

double SideThrusterModulator::modulate(double fs) {
  if (modulation_ == SideModulation::kOff)
    return fs;
  if (std::abs(fs) > dead_band_) {
    sum_ = 0.0;
    return fs;
  }
  sum_ += fs;
  if (sum_ >= 0.5) {
    sum_ -= 1.0;
    return 1.0;
  }
  if (sum_ <= -0.5) {
    sum_ += 1.0;
    return -1.0;
  }
  return 0.0;
}

}  // namespace hydestoc
