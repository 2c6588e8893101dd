#include "components/mpc/disturbance_estimate.h"

#include <algorithm>
#include <cmath>

namespace hydestoc {

DisturbanceEstimate::DisturbanceEstimate(double time_constant_s, double step_s)
    : weight_(time_constant_s > 0.0 ? std::min(1.0, step_s / time_constant_s) : 1.0) {}

void DisturbanceEstimate::observe(double residual_mps2) {
  mean_square_ += weight_ * (residual_mps2 * residual_mps2 - mean_square_);
}

double DisturbanceEstimate::rms_mps2() const {
  return std::sqrt(mean_square_);
}

}  // namespace hydestoc
