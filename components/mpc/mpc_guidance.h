#pragma once

// Receding-horizon optimal-control guidance ("mpc"). Every step it plans
// the rest of the descent from the measurement (landing_plan_cost.h: a free
// horizon, piecewise-constant controls, touchdown at the pad) with Ceres,
// warm-started from the last step's plan (retried from a cold guess within
// the step when that plan is unusable), and flies the plan's first knot:
//   - the throttle: at or above the engine's minimum as it is; below it (the
//     engine cannot burn between off and its minimum) as a pulse train of off
//     and minimum throttle whose mean is the plan's (sigma-delta);
//   - the side power: as planned; the arbiter's side modulation
//     (--side-modulation sigma-delta) realises what lies in the dead band;
//   - the nozzle: as planned.
// Its descent envelope, a margin against what the plan cannot foresee, is
// weighted in proportion to the disturbance it measures (the vertical
// acceleration its model did not predict for the command it sent), so that a
// vehicle meeting none brakes late and hard, near the propellant optimum.
// While another source flies (above a switch, in a blend) the MPC's command
// is not what flew, the difference reads as a disturbance, and the envelope
// stays on after the MPC takes over until the estimate has forgotten it.
// The budget is an iteration cap, never time, and the solver runs on one
// thread with dense linear algebra, so a command depends on its inputs alone.
// A plan that ends farther from its touchdown than the validity bounds, or a
// solver failure, gives no command: the arbiter falls back (and counts it).
// With a foot down every command is zero, as the dynamics holds them.

#include <cstdint>
#include <optional>
#include <vector>

#include "components/mpc/disturbance_estimate.h"
#include "components/mpc/mpc_config.h"
#include "components/mpc/plan_model.h"
#include "sim/engine_pulses.h"
#include "sim/signals.h"
#include "sim/vehicle_config.h"

namespace hydestoc {

/// What the last solve did (for benchmarks and logs).
struct MpcSolveStats {
  int iterations = 0;  ///< of both solves when the warm one was retried
  bool converged = false;
  bool retried = false;  ///< the warm plan was unusable and the cold guess solved again
  double horizon_s = 0.0;
  double miss_m = 0.0;           ///< of the plan's touchdown from the target
  double speed_error_mps = 0.0;  ///< of the plan's touchdown velocity
  double envelope_weight = 0.0;  ///< the descent envelope's share of its weight, [0, 1]
};

/// Copyable; reset() for every episode.
class MpcGuidance {
 public:
  MpcGuidance(const MpcConfig& config, const VehicleConfig& vehicle);
  void reset();
  /// The command for step m.step; none when no usable plan was found.
  std::optional<ActuatorCommand> command(const Measurement& m);
  const MpcSolveStats& last_solve() const { return stats_; }

 private:
  void cold_start(const Measurement& m, double mass_kg);
  /// Improves plan_ from its current value within the budget; whether the
  /// result is usable (the validity bounds, finite, no solver failure).
  bool solve(const Measurement& m, const MpcConfig& config, const PlanModel& model,
             const PlanState<double>& start, int max_iterations);
  /// Compares the motion since the last step with what the command sent
  /// then should have done, and feeds the difference to disturbance_.
  void observe_last_command(const Measurement& m, const PlanState<double>& start);
  /// The descent envelope's share of its weight for the disturbance seen.
  double envelope_weight() const;

  /// A step's command as sent and the state it was planned from.
  struct Sent {
    std::int64_t step = 0;
    PlanModel model;
    PlanState<double> start;
    PlanControl<double> control;
  };

  MpcConfig config_;
  VehicleConfig vehicle_;
  std::vector<double> plan_;        ///< the normalised plan (landing_plan_cost.h)
  std::vector<double> last_flown_;  ///< the first knot flown last step, normalised
  bool warm_ = false;
  EnginePulseTrain engine_;  ///< a planned throttle below the minimum as pulses
  DisturbanceEstimate disturbance_;
  std::optional<Sent> last_sent_;
  MpcSolveStats stats_;
};

}  // namespace hydestoc
