#pragma once

// Fitting the PID gains by nonlinear least squares (Ceres) over a fixed,
// seeded ensemble of episodes flown on the local rig with the base setup's
// guidance: PID alone, or HYDESTOC, where the PID is fitted on the states
// the upper source hands over (with the arbiter's blend and side
// modulation as set). Each episode gives
// residuals Ceres can work with, finite for every input:
//   per-step tracking: the RMS of the lateral offset and of the tilt;
//   terminal: miss distance, touchdown vx and vy, tilt at touchdown and the
//   propellant used, each over its scale;
// an episode that does not end at rest on its feet (crash, out of bounds,
// tipping, timeout) gets the large finite kFailedResidual on every terminal
// term instead. Every gain is fitted within bounds (through a tanh map),
// with forward differences on a fixed step that suits a simulated cost.

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "components/pid/pid.h"
#include "components/rig/local_rig.h"

namespace hydestoc {

/// Part of the training ensemble: `episodes` episodes of a scenario set.
struct EnsemblePart {
  std::string scenario;
  std::uint64_t episodes = 0;
};

/// "reference:10,dispersed:10"; refused naming `what`.
std::vector<EnsemblePart> parse_ensemble(const std::string& text, const std::string& what);

/// The residuals' scales: what counts as one unit of each error (SI units,
/// angles in radians).
struct ResidualScales {
  double lateral_rms_m = 0.5, tilt_rms_rad = 0.05;
  double miss_m = 0.1, td_vx_mps = 0.2, td_vy_mps = 0.5, td_tilt_rad = 0.035, fuel_kg = 1.0;
};

/// Sets one scale from "NAME=VALUE" (miss=0.05); refused naming `what`.
void set_residual_scale(ResidualScales& scales, const std::string& text, const std::string& what);

struct PidFitOptions {
  std::vector<EnsemblePart> ensemble;
  ResidualScales scales;
  std::uint64_t seed = 1;  ///< the ensemble's base seed
  int max_iterations = 20;
  double step = 0.1;             ///< forward-difference step in u (gain = mid + half tanh(u))
  double initial_radius = 10.0;  ///< Ceres' initial trust-region radius
  int jobs = 1;  ///< threads over the ensemble's episodes; the result is the same for any
  /// Bounds (lo, hi) in place of a gain's default ones, by the gain's name
  /// ("side_thrusters.x_coupling"); the defaults are in pid_fit.cpp.
  std::map<std::string, std::pair<double, double>> bounds;
};

/// Sets one gain's bounds from "GAIN=LO:HI"; refused naming `what`.
void set_gain_bound(PidFitOptions& options, const std::string& text, const std::string& what);

struct PidFitResult {
  PidGains gains;
  double initial_cost = 0.0, final_cost = 0.0;
  std::string summary;  ///< Ceres' full report
};

/// The residual vector of one set of gains (exposed for tests).
std::vector<double> pid_fit_residuals(const RigSetup& base, const PidFitOptions& options,
                                      const PidGains& gains);

/// Fits from `base.gains`; refuses an empty ensemble or unknown set.
PidFitResult fit_pid_gains(const RigSetup& base, const PidFitOptions& options);

}  // namespace hydestoc
