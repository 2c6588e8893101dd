#include "components/pid/pid_source.h"

#include <memory>

namespace hydestoc {

GuidanceSource pid_source(const PidGains& gains, const VehicleConfig& vehicle) {
  auto pid = std::make_shared<Pid>(gains, vehicle.leg_foot_m);
  return {
      [pid] { pid->reset(); },
      [pid](const Measurement& m) -> std::optional<ActuatorCommand> { return pid->command(m); }};
}

}  // namespace hydestoc
