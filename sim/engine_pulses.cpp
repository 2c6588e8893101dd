#include "sim/engine_pulses.h"

#include <algorithm>

namespace hydestoc {

double EnginePulseTrain::throttle(double wanted) {
  if (wanted >= offset_) {
    sum_ = 0.0;
    return wanted;
  }
  sum_ += wanted;
  const double flown = sum_ >= 0.5 * offset_ ? offset_ : 0.0;
  sum_ -= flown;
  return flown;
}

double EnginePulseTrain::command_for(double throttle) const {
  return throttle > 0.0 ? std::max((throttle - offset_) / gain_, 1e-9) : 0.0;
}

double EnginePulseTrain::extended_command(double fe) {
  if (fe > 0.0) {
    sum_ = 0.0;
    return fe;
  }
  return command_for(throttle(std::max(0.0, offset_ + gain_ * fe)));
}

}  // namespace hydestoc
