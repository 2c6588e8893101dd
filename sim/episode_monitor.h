#pragma once

// Decides, after every step, whether the episode has ended and how
// (docs/vehicle-model.md, "Episode outcomes"): a crash (body or nozzle contact, a touchdown
// faster than the legs take, tilt past the limit), out of bounds, at rest
// (both feet down, slow and steady for the hold time: landed, or
// landed_off_pad with a foot off the pad), or a timeout. When several hold
// in one step, that order decides.

#include <array>
#include <optional>

#include "sim/episode_result.h"
#include "sim/episode_rules.h"
#include "sim/signals.h"
#include "sim/vehicle_config.h"

namespace hydestoc {

/// The first foot contact of an episode, at the contact instant.
struct Touchdown {
  double vx_mps = 0.0;
  double vy_mps = 0.0;
  double tilt_rad = 0.0;
};

/// What the dynamics knows of a finished step.
struct StepReport {
  VehicleState state;          ///< after the step
  double lowest_hull_m = 0.0;  ///< lowest body corner or nozzle exit above the surface
  bool lowest_hull_is_nozzle = false;
  std::array<double, 2> foot_x_m{};    ///< left, right
  std::optional<Touchdown> touchdown;  ///< set in the step of the first contact
  double initial_propellant_kg = 0.0;
};

/// Copyable; reset() starts a new episode.
class EpisodeMonitor {
 public:
  EpisodeMonitor(const EpisodeRules& rules, const VehicleConfig& vehicle);

  void reset();
  /// Returns true once the episode has ended (and for every call after).
  bool observe(const StepReport& report);
  /// Ends the episode as a rig fault (a lost member, no usable command).
  void end_as_rig_fault(const StepReport& last, const std::string& reason);

  bool done() const { return done_; }
  bool touched_down() const { return result_.touched_down; }
  /// Valid once done().
  const EpisodeResult& result() const { return result_; }

 private:
  void finish(Outcome outcome, std::string reason, const StepReport& report, double time_s);

  EpisodeRules rules_;
  double pad_half_length_m_;
  double bound_x_m_;
  double bound_top_m_;
  double tilt_limit_rad_;
  double max_touchdown_vy_mps_;
  double step_s_;

  EpisodeResult result_;
  bool done_ = false;
  std::optional<double> rest_since_s_;
};

}  // namespace hydestoc
