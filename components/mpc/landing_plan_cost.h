#pragma once

// The MPC's cost: a plan of `knots` piecewise-constant controls over a free
// horizon (its last parameter, so the plan chooses when to touch down) is
// rolled out through the plan model from the measured state, and priced as
// least squares:
//   - at the horizon's end (touchdown), the feet at the pad's height, the
//     vertical speed at the planned touchdown speed, and x, vx, theta, omega
//     at zero;
//   - the propellant the plan burns (linear in the throttle: the residual is
//     its square root), so that it neither hovers nor brakes early;
//   - the tilt at every knot, a foot below the pad before the end, and the
//     pose outside the glide cone (plan.glide_slope) or sinking faster than
//     the descent envelope (plan.descent_slope_per_s);
//   - the throttle above a comfortable level, so that the plan keeps
//     headroom for what it cannot foresee (gusts, thrust noise) and brakes
//     a little early rather than at the engine's limit;
//   - each control's change from one knot to the next, the first knot's
//     change from the command flown last step, and the horizon's from the
//     last plan's (one step shorter), so that a plan does not hop to
//     another touchdown time from one step to the next.
// Parameters are normalised: throttle in [0, 1] of the plan's top, side in
// [-1, 1], nozzle in [-1, 1] of the plan's gimbal limit, then the horizon in
// seconds.

#include <cmath>
#include <vector>

#include "components/mpc/mpc_config.h"
#include "components/mpc/plan_model.h"

namespace hydestoc {

/// Index of a knot's control in the parameter vector.
inline constexpr int kThrottle = 0, kSide = 1, kNozzle = 2, kControls = 3;

/// What a plan ends at, in the vehicle model's pose (docs/vehicle-model.md), and the propellant it burns.
template <typename T>
struct PlanEnd {
  PlanState<T> touchdown;  ///< of the bottom centre
  T feet_height;
  T propellant_kg;
};

/// Rolls the plan `z` out from `start`; calls `at_knot(k, bottom_pose)` at
/// the end of every knot.
template <typename T, typename AtKnot>
PlanEnd<T> roll_out(const PlanModel& model, const MpcConfig& config, const double flow_per_throttle,
                    const PlanState<double>& start, const T* z, AtKnot&& at_knot) {
  const int n = config.knots;
  const T horizon = z[kControls * n];
  const T dt = horizon / static_cast<double>(n * config.substeps_per_knot);
  PlanState<T> s{T(start.x), T(start.y), T(start.vx), T(start.vy), T(start.theta), T(start.omega)};
  T throttle_sum(0.0);
  for (int k = 0; k < n; ++k) {
    const PlanControl<T> c{config.throttle_max * z[kControls * k + kThrottle],
                           z[kControls * k + kSide],
                           config.nozzle_max_rad * z[kControls * k + kNozzle]};
    throttle_sum += c.throttle;
    for (int j = 0; j < config.substeps_per_knot; ++j)
      s = plan_step(model, s, c, dt);
    at_knot(k, bottom_pose(model, s));
  }
  const PlanState<T> end = bottom_pose(model, s);
  return PlanEnd<T>{end, feet_height(model, end),
                    flow_per_throttle * throttle_sum * horizon / static_cast<double>(n)};
}

class LandingPlanCost {
 public:
  LandingPlanCost(const PlanModel& model, const MpcConfig& config, double flow_per_throttle,
                  const PlanState<double>& start, const std::vector<double>& last_flown,
                  double expected_horizon_s)
      : model_(model),
        config_(config),
        flow_per_throttle_(flow_per_throttle),
        start_(start),
        last_flown_(last_flown),
        expected_horizon_s_(expected_horizon_s) {}

  static int residual_count(const MpcConfig& c) { return 8 * c.knots + 7; }
  static int parameter_count(const MpcConfig& c) { return kControls * c.knots + 1; }

  template <typename T>
  bool operator()(T const* const* parameters, T* r) const {
    using std::sqrt;
    const T* z = parameters[0];
    const MpcWeights& w = config_.weights;
    const int n = config_.knots;
    int i = 0;
    const PlanEnd<T> end =
        roll_out(model_, config_, flow_per_throttle_, start_, z, [&](int k, const PlanState<T>& b) {
          using std::sqrt;
          r[i++] = w.path_theta * b.theta;
          const T outside = sqrt(b.x * b.x + 1e-8) - config_.glide_offset_m -
                            config_.glide_slope * feet_height(model_, b);
          r[i++] = outside > 0.0 ? w.glide * outside : T(0.0);
          const T too_fast = -b.vy - config_.descent_offset_mps -
                             config_.descent_slope_per_s * feet_height(model_, b);
          r[i++] = too_fast > 0.0 ? w.descent * too_fast : T(0.0);
          if (k + 1 < n) {
            const T below = -lower_foot_height(model_, b);
            r[i++] = below > 0.0 ? w.ground * below : T(0.0);
          }
        });
    r[i++] = w.x * end.touchdown.x;
    r[i++] = w.vx * end.touchdown.vx;
    r[i++] = w.y * end.feet_height;
    r[i++] = w.vy * (end.touchdown.vy - config_.touchdown_vy_mps);
    r[i++] = w.theta * end.touchdown.theta;
    r[i++] = w.omega * end.touchdown.omega;
    r[i++] = sqrt(w.fuel * end.propellant_kg + 1e-12);
    r[i++] = w.horizon_jump * (z[kControls * n] - expected_horizon_s_);
    for (int k = 0; k < n; ++k) {
      const T over = config_.throttle_max * z[kControls * k + kThrottle] - config_.throttle_comfort;
      r[i++] = over > 0.0 ? w.margin * over : T(0.0);
    }
    for (int c = 0; c < kControls; ++c)
      r[i++] = w.smooth * (z[c] - last_flown_[static_cast<std::size_t>(c)]);
    for (int k = 1; k < n; ++k) {
      for (int c = 0; c < kControls; ++c)
        r[i++] = w.smooth * (z[kControls * k + c] - z[kControls * (k - 1) + c]);
    }
    return true;
  }

 private:
  const PlanModel& model_;
  const MpcConfig& config_;
  double flow_per_throttle_;
  PlanState<double> start_;
  const std::vector<double>& last_flown_;
  double expected_horizon_s_;
};

}  // namespace hydestoc
