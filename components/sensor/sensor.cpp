#include "components/sensor/sensor.h"

namespace hydestoc {

void Sensor::reset(const SensorSpec& spec, std::uint64_t stream) {
  spec_ = spec;
  rng_ = Rng(stream);
}

Measurement Sensor::measure(const VehicleState& truth) {
  Measurement m = exact_measurement(truth);
  double* const values[] = {&m.x_m, &m.y_m, &m.vx_mps, &m.vy_mps, &m.theta_rad, &m.omega_radps};
  for (std::size_t i = 0; i < spec_.sigma.size(); ++i) {
    *values[i] = *values[i] + spec_.bias[i] + spec_.sigma[i] * rng_.normal();
  }
  return m;
}

}  // namespace hydestoc
