#pragma once

// The sensor component: measurement = truth + bias + sigma * N(0, 1) on x,
// y, vx, vy, theta and omega; foot contacts pass through. Six normals are
// drawn every step from its stream (the episode plan's "sensor"), whatever
// the sigmas, so that a change of one sigma leaves the others' draws alone.

#include <cstdint>

#include "sim/base/rng.h"
#include "sim/scenario.h"
#include "sim/signals.h"

namespace hydestoc {

/// Copyable.
class Sensor {
 public:
  void reset(const SensorSpec& spec, std::uint64_t stream);
  /// Resets to the episode plan's sensor and stream (both rigs start so).
  void reset(const Scenario& plan) { reset(plan.sensor, plan.streams.sensor); }
  Measurement measure(const VehicleState& truth);

 private:
  SensorSpec spec_;
  Rng rng_{0};
};

}  // namespace hydestoc
