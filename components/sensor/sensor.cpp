#include "components/sensor/sensor.h"

namespace hydestoc {

void Sensor::reset(const SensorSpec& spec, std::uint64_t episode_seed) {
  spec_ = spec;
  rng_ = Rng(stream_seed(episode_seed, "sensor"));
}

Measurement Sensor::measure(const VehicleState& truth) {
  const std::array<double, 6> values{truth.x_m,    truth.y_m,       truth.vx_mps,
                                     truth.vy_mps, truth.theta_rad, truth.omega_radps};
  std::array<double, 6> measured{};
  for (std::size_t i = 0; i < values.size(); ++i) {
    measured[i] = values[i] + spec_.bias[i] + spec_.sigma[i] * rng_.normal();
  }
  Measurement m;
  m.step = truth.step;
  m.x_m = measured[0];
  m.y_m = measured[1];
  m.vx_mps = measured[2];
  m.vy_mps = measured[3];
  m.theta_rad = measured[4];
  m.omega_radps = measured[5];
  m.foot_contact = truth.foot_contact;
  return m;
}

}  // namespace hydestoc
