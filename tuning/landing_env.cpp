#include "tuning/landing_env.h"

#include <algorithm>
#include <cmath>

#include "components/ddpg/policy.h"
#include "sim/actuators.h"
#include "sim/normalised_state.h"

namespace hydestoc {
namespace {

/// The arbiter of a rig flown by the agent alone.
ArbiterSettings agent_only(const ArbiterSettings& setup, bool tvc) {
  ArbiterSettings s;
  s.rule = GuidanceRule{kDdpgSource, ""};
  s.tvc = tvc;
  s.side_modulation = setup.side_modulation;
  return s;
}

}  // namespace

LandingEnv::LandingEnv(const RigSetup& setup, const RewardShaping& rsf, bool tvc)
    : setup_(setup),
      rsf_(rsf),
      set_(&setup_.scenarios.set(setup_.scenario_set)),
      arbiter_(agent_only(setup_.arbiter, tvc), setup_.vehicle),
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
  arbiter_.reset();
  touched_down_ = false;
  measurement_ = sensor_.measure(state_);
  return Policy::features(measurement_);
}

TrainingEnvironment::Score LandingEnv::score() const {
  const EpisodeResult& r = dynamics_.result();
  return {r.fitness, r.outcome == Outcome::kLanded, outcome_name(r.outcome)};
}

EnvStep LandingEnv::step(const Eigen::VectorXf& action) {
  const VehicleConfig& v = setup_.vehicle;
  const ActuatorCommand wanted{
      static_cast<double>(action[0]), static_cast<double>(action[1]),
      std::clamp(static_cast<double>(action[2]), -1.0, 1.0) * v.nozzle_max_angle_rad};
  // A non-finite action (a diverged network) flies nothing.
  const ActuatorCommand c =
      arbiter_.select(measurement_, {{kDdpgSource, wanted}}).command.value_or(ActuatorCommand{});
  const double throttle = main_throttle(v, c.fe);
  const double side = side_power(v, c.fs);

  const double before = potential();
  const NormalisedState last = normalise(exact_measurement(state_));
  const bool airborne = !state_.foot_contact[0] && !state_.foot_contact[1];
  const WindForce wind = wind_.force(state_);
  state_ = dynamics_.step(c, wind);
  measurement_ = sensor_.measure(state_);

  EnvStep out;
  out.features = Policy::features(measurement_);
  out.reward = rsf_.step_reward(before, potential(), throttle, side, c.psi_rad);
  if (airborne && (state_.foot_contact[0] || state_.foot_contact[1]) && !touched_down_) {
    touched_down_ = true;
    out.reward += rsf_.touchdown_reward(last);
  }
  if (dynamics_.done()) {
    out.done = true;
    const Outcome o = dynamics_.result().outcome;
    out.terminal = o != Outcome::kTimeout;
    if (out.terminal)
      out.reward = rsf_.terminal_reward(o == Outcome::kLanded, dynamics_.result().fitness);
  }
  return out;
}

}  // namespace hydestoc
