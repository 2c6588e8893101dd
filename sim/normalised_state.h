#pragma once

// The normalised state of the original environment (docs/vehicle-model.md,
// "The normalised state"), which the reference PID and the reward work on:
//   dx = x/16.5, dy = (y - 0.01)/16.5 - 0.03, vx' = 0.275 vx, vy' = 0.2167 vy,
//   theta, omega' = omega/3.

#include "sim/signals.h"

namespace hydestoc {

struct NormalisedState {
  double dx = 0.0, dy = 0.0, vx = 0.0, vy = 0.0, theta = 0.0, omega = 0.0;
};

inline NormalisedState normalise(const Measurement& m) {
  return NormalisedState{m.x_m / 16.5,     (m.y_m - 0.01) / 16.5 - 0.03,
                         0.275 * m.vx_mps, 0.2167 * m.vy_mps,
                         m.theta_rad,      m.omega_radps / 3.0};
}

}  // namespace hydestoc
