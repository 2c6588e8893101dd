#include "components/arbiter/side_modulation.h"

#include <cmath>

namespace hydestoc {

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
