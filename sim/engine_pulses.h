#pragma once

// The main engine burns off or from its minimum throttle up (docs/vehicle-model.md:
// p = offset + gain*fe for fe > 0), so a law cannot ask it for less than the
// minimum, whose thrust outweighs the vehicle near the ground. A throttle
// below the minimum flies as a deterministic train of off and minimum steps
// whose mean is the one wanted (sigma-delta): each step adds it to a running
// sum, and the minimum fires, and is taken off the sum, once the sum reaches
// half of it. The MPC flies its plan so; a DDPG policy may be trained and
// flown so (`below_minimum: pulses`), its fe then the affine throttle line
// extended below 0.

#include "sim/vehicle_config.h"

namespace hydestoc {

/// Copyable; reset() for every episode.
class EnginePulseTrain {
 public:
  explicit EnginePulseTrain(const VehicleConfig& vehicle)
      : offset_(vehicle.main_throttle_offset), gain_(vehicle.main_throttle_gain) {}
  void reset() { sum_ = 0.0; }
  /// The throttle to fly for a wanted one (at least 0): the wanted one at or
  /// above the minimum, else 0 or the minimum.
  double throttle(double wanted);
  /// The main-engine command that flies `throttle` (0 or at least the
  /// minimum): 0 off, the minimum fe = 0+.
  double command_for(double throttle) const;
  /// The command to fly for an fe whose mean throttle is offset + gain*fe
  /// (at least 0) over the whole of [-1, 1]: fe > 0 as it is, fe <= 0 as
  /// pulses.
  double extended_command(double fe);

 private:
  double offset_;
  double gain_;
  double sum_ = 0.0;
};

}  // namespace hydestoc
