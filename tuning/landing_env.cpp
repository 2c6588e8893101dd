#include "tuning/landing_env.h"

#include <algorithm>
#include <cmath>

#include "components/ddpg/policy.h"
#include "sim/normalised_state.h"

namespace hydestoc {
LandingEnv::LandingEnv(const RigSetup& setup, const RewardShaping& rsf, bool tvc)
    : setup_(setup),
      rsf_(rsf),
      tvc_(tvc),
      set_(&setup_.scenarios.set(setup_.scenario_set)),
      dynamics_(setup_.vehicle, setup_.scenarios.rules) {}

double LandingEnv::potential() const {
  return rsf_.potential(normalise(exact_measurement(state_)), state_.foot_contact[0],
                        state_.foot_contact[1]);
}

Eigen::VectorXf LandingEnv::reset(std::uint64_t base_seed, std::uint64_t index) {
  Scenario sc = draw_scenario(*set_, setup_.vehicle, base_seed, index);
  if (setup_.wind)
    sc.wind = setup_.scenarios.wind(*setup_.wind);
  state_ = dynamics_.reset(sc);
  sensor_.reset(sc.sensor, sc.seed);
  wind_.reset(sc.wind, sc.seed);
  measurement_ = sensor_.measure(state_);
  return Policy::features(measurement_);
}

TrainingEnvironment::Score LandingEnv::score() const {
  const EpisodeResult& r = dynamics_.result();
  return {r.fitness, r.outcome == Outcome::kLanded, outcome_name(r.outcome)};
}

EnvStep LandingEnv::step(const Eigen::VectorXf& action) {
  const VehicleConfig& v = setup_.vehicle;
  ActuatorCommand c;
  c.fe = std::clamp(static_cast<double>(action[0]), 0.0, 1.0);
  c.fs = std::clamp(static_cast<double>(action[1]), -1.0, 1.0);
  c.psi_rad =
      tvc_ ? std::clamp(static_cast<double>(action[2]), -1.0, 1.0) * v.nozzle_max_angle_rad : 0.0;
  const double throttle = c.fe > 0.0 ? v.main_throttle_offset + v.main_throttle_gain * c.fe : 0.0;
  const double side = std::abs(c.fs) > v.side_dead_band ? std::abs(c.fs) : 0.0;

  const double before = potential();
  const WindForce wind = wind_.force(state_);
  state_ = dynamics_.step(c, wind);
  measurement_ = sensor_.measure(state_);

  EnvStep out;
  out.features = Policy::features(measurement_);
  out.reward = rsf_.step_reward(before, potential(), throttle, side, c.psi_rad);
  if (dynamics_.done()) {
    out.done = true;
    const Outcome o = dynamics_.result().outcome;
    out.terminal = o != Outcome::kTimeout;
    if (o == Outcome::kLanded)
      out.reward = 10.0;
    if (out.terminal && o != Outcome::kLanded)
      out.reward = -10.0;
  }
  return out;
}

}  // namespace hydestoc
