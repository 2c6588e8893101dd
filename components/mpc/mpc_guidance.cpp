#include "components/mpc/mpc_guidance.h"

#include <ceres/ceres.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "components/mpc/landing_plan_cost.h"

namespace hydestoc {
namespace {

/// Parameters per pass of automatic differentiation.
constexpr int kStride = 8;

bool finite(const std::vector<double>& v) {
  return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

}  // namespace

MpcGuidance::MpcGuidance(const MpcConfig& config, const VehicleConfig& vehicle)
    : config_(config),
      vehicle_(vehicle),
      plan_(static_cast<std::size_t>(LandingPlanCost::parameter_count(config))),
      last_flown_(kControls, 0.0),
      engine_(vehicle),
      disturbance_(config.disturbance_memory_s, vehicle.step_s) {}

void MpcGuidance::reset() {
  warm_ = false;
  engine_.reset();
  disturbance_.reset();
  last_sent_.reset();
  stats_ = {};
}

// A first guess: fall freely, then brake at the comfortable throttle so as
// to stop at the pad; or, already too fast for that, brake at the constant
// rate that stops the fall there.
void MpcGuidance::cold_start(const Measurement& m, double mass_kg) {
  const double g = vehicle_.gravity_mps2;
  const double height = std::max(0.1, m.y_m + vehicle_.leg_foot_m[1]);
  const double v0 = std::max(0.0, -m.vy_mps);
  const double comfort =
      std::max(0.5, config_.throttle_comfort * vehicle_.main_thrust_per_throttle_n / mass_kg - g);
  double fall_s = 0.0, horizon = 0.0, braking_throttle = config_.throttle_comfort;
  if (v0 * v0 < 2.0 * height * comfort) {
    const double v1 = std::sqrt((v0 * v0 + 2.0 * g * height) * comfort / (comfort + g));
    fall_s = (v1 - v0) / g;
    horizon = fall_s + v1 / comfort;
  } else {
    horizon = 2.0 * height / v0;
    braking_throttle = mass_kg * (g + v0 / horizon) / vehicle_.main_thrust_per_throttle_n;
  }
  horizon = std::clamp(horizon, config_.horizon_min_s, config_.horizon_max_s);
  for (int k = 0; k < config_.knots; ++k) {
    const double t = (k + 0.5) * horizon / config_.knots;
    const double throttle = t < fall_s ? 0.0 : braking_throttle / config_.throttle_max;
    plan_[static_cast<std::size_t>(kControls * k + kThrottle)] = std::clamp(throttle, 0.0, 1.0);
    plan_[static_cast<std::size_t>(kControls * k + kSide)] = 0.0;
    plan_[static_cast<std::size_t>(kControls * k + kNozzle)] = 0.0;
  }
  plan_.back() = horizon;
  for (int c = 0; c < kControls; ++c)
    last_flown_[static_cast<std::size_t>(c)] = plan_[static_cast<std::size_t>(c)];
}

void MpcGuidance::observe_last_command(const Measurement& m, const PlanState<double>& start) {
  if (!last_sent_ || last_sent_->step + 1 != m.step)
    return;
  const PlanState<double> predicted =
      plan_step(last_sent_->model, last_sent_->start, last_sent_->control, vehicle_.step_s);
  // Only the vertical axis: sideways the thrusters' dead band and the
  // arbiter's pulses would read as a disturbance.
  disturbance_.observe((start.vy - predicted.vy) / vehicle_.step_s);
}

double MpcGuidance::envelope_weight() const {
  if (config_.envelope_full_at_mps2 <= 0.0)
    return 1.0;
  return std::min(1.0, disturbance_.rms_mps2() / config_.envelope_full_at_mps2);
}

bool MpcGuidance::solve(const Measurement& m, const MpcConfig& config, const PlanModel& model,
                        const PlanState<double>& start, int max_iterations) {
  const double expected_horizon = plan_.back();  // within its bounds on either path
  ceres::Problem problem;
  auto* cost = new ceres::DynamicAutoDiffCostFunction<LandingPlanCost, kStride>(new LandingPlanCost(
      model, config, vehicle_.main_flow_kgps_per_throttle, start, last_flown_, expected_horizon));
  cost->AddParameterBlock(LandingPlanCost::parameter_count(config));
  cost->SetNumResiduals(LandingPlanCost::residual_count(config));
  double* z = plan_.data();
  problem.AddResidualBlock(cost, nullptr, z);
  for (int k = 0; k < config.knots; ++k) {
    problem.SetParameterLowerBound(z, kControls * k + kThrottle, 0.0);
    problem.SetParameterUpperBound(z, kControls * k + kThrottle, 1.0);
    for (int c : {kSide, kNozzle}) {
      problem.SetParameterLowerBound(z, kControls * k + c, -1.0);
      problem.SetParameterUpperBound(z, kControls * k + c, 1.0);
    }
  }
  const int horizon_index = kControls * config.knots;
  problem.SetParameterLowerBound(z, horizon_index, config.horizon_min_s);
  problem.SetParameterUpperBound(z, horizon_index, config.horizon_max_s);

  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.num_threads = 1;
  options.max_num_iterations = max_iterations;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);

  const PlanEnd<double> end = roll_out(model, config, vehicle_.main_flow_kgps_per_throttle, start,
                                       z, [](int, const PlanState<double>&) {});
  stats_.iterations += static_cast<int>(summary.iterations.size()) - 1;
  stats_.converged = summary.termination_type == ceres::CONVERGENCE;
  stats_.horizon_s = plan_.back();
  stats_.miss_m = std::hypot(end.touchdown.x, end.feet_height);
  stats_.speed_error_mps = std::hypot(end.touchdown.vx, end.touchdown.vy - config.touchdown_vy_mps);
  spdlog::debug(
      "mpc step {}: {} iterations ({}), horizon {:.3f} s, plan ends {:.3f} m and {:.3f} m/s off "
      "its touchdown",
      m.step, summary.iterations.size() - 1, stats_.converged ? "converged" : "at the cap",
      stats_.horizon_s, stats_.miss_m, stats_.speed_error_mps);
  return summary.termination_type != ceres::FAILURE && finite(plan_) &&
         stats_.miss_m <= config.max_miss_m && stats_.speed_error_mps <= config.max_speed_error_mps;
}

std::optional<ActuatorCommand> MpcGuidance::command(const Measurement& m) {
  if (m.foot_contact[0] || m.foot_contact[1])
    return ActuatorCommand{};
  const PlanModel model = plan_model(vehicle_, std::max(0.0, m.propellant_kg));
  const PlanState<double> start = plan_state(model, m);
  observe_last_command(m, start);
  last_sent_.reset();
  stats_ = {};
  stats_.envelope_weight = envelope_weight();
  MpcConfig config = config_;
  config.weights.descent *= stats_.envelope_weight;
  bool usable = false;
  if (warm_) {
    usable = solve(m, config, model, start, config_.max_iterations_warm);
    stats_.retried = !usable;
  }
  // A warm start that leads nowhere (a gust, or a first plan stopped at its
  // cap) is retried from the cold guess within the step, so the arbiter
  // falls back only when that fails too.
  if (!usable) {
    cold_start(m, model.mass_kg);
    usable = solve(m, config, model, start, config_.max_iterations_cold);
  }
  if (!usable) {
    warm_ = false;
    return std::nullopt;
  }
  warm_ = true;
  for (int c = 0; c < kControls; ++c)
    last_flown_[static_cast<std::size_t>(c)] = plan_[static_cast<std::size_t>(c)];
  const double throttle = engine_.throttle(config_.throttle_max * plan_[kThrottle]);
  ActuatorCommand out;
  out.fe = engine_.command_for(throttle);
  out.fs = plan_[kSide];
  out.psi_rad = config_.nozzle_max_rad * plan_[kNozzle];
  last_sent_ = Sent{m.step, model, start, {throttle, out.fs, out.psi_rad}};
  // The next plan starts one step later, one step nearer touchdown.
  plan_.back() = std::max(config_.horizon_min_s, plan_.back() - vehicle_.step_s);
  return out;
}

}  // namespace hydestoc
