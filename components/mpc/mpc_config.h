#pragma once

// The MPC guidance's settings (config/mpc.yaml, config/FORMATS.md): the plan's
// shape, its limits, the weights of its cost and the solver's budget.

#include <filesystem>

#include "sim/base/config_reader.h"

namespace hydestoc {

struct MpcWeights {
  double x = 0.0, vx = 0.0, y = 0.0, vy = 0.0, theta = 0.0, omega = 0.0;  ///< at touchdown
  double fuel = 0.0;          ///< on the planned propellant, kg
  double smooth = 0.0;        ///< on each control's change between knots (normalised)
  double path_theta = 0.0;    ///< on the tilt at every knot, rad
  double ground = 0.0;        ///< on a foot below the pad before the plan's end, m
  double margin = 0.0;        ///< on the throttle above plan.throttle_comfort
  double glide = 0.0;         ///< on the pose outside the glide cone, m
  double descent = 0.0;       ///< on a sink rate above the descent envelope, m/s
  double horizon_jump = 0.0;  ///< on the horizon's change from the last plan's, s
};

struct MpcConfig {
  int knots = 0;              ///< control intervals over the horizon
  int substeps_per_knot = 0;  ///< midpoint steps of the model per interval
  double horizon_min_s = 0.0;
  double horizon_max_s = 0.0;
  double throttle_max = 0.0;      ///< of the main engine's p, below the engine's own top
  double throttle_comfort = 0.0;  ///< above it the plan pays `margin`: headroom for gusts
  double nozzle_max_rad = 0.0;    ///< below the gimbal's own limit
  double touchdown_vy_mps = 0.0;  ///< the planned vertical speed at touchdown (< 0: down)
  /// The glide cone: at every knot |x| <= glide_offset + glide_slope * feet
  /// height, so that the plan moves sideways high up, not skimming the pad.
  double glide_slope = 0.0;
  double glide_offset_m = 0.0;
  /// The descent envelope: at every knot the sink rate <= descent_offset +
  /// descent_slope * feet height, so that the plan brakes before the pad,
  /// not at its last moment with the engine at its limit.
  double descent_slope_per_s = 0.0;
  double descent_offset_mps = 0.0;
  MpcWeights weights;
  int max_iterations_cold = 0;  ///< the first solve of an episode
  int max_iterations_warm = 0;  ///< every later one (warm-started)
  /// A plan ending farther than these from the touchdown it aims at is no
  /// plan: the command is marked invalid and the arbiter falls back.
  double max_miss_m = 0.0;
  double max_speed_error_mps = 0.0;
  /// The descent envelope's weight in proportion to the disturbance the
  /// plan model does not explain (disturbance_estimate.h): full from this
  /// rms vertical acceleration up, none without any; 0: always full.
  double envelope_full_at_mps2 = 0.0;
  double disturbance_memory_s = 1.0;  ///< how long a disturbance is remembered
};

MpcConfig load_mpc_config(const std::filesystem::path& file);
MpcConfig parse_mpc_config(const ConfigNode& root);

}  // namespace hydestoc
