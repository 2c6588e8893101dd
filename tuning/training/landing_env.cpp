#include "tuning/training/landing_env.h"

#include <algorithm>
#include <cmath>

#include "components/ddpg/policy.h"
#include "sim/actuators.h"
#include "sim/normalised_state.h"

namespace hydestoc {
namespace {

/// The rig flown by the agent alone, as the source "ddpg".
RigSetup agent_only(const RigSetup& setup, bool tvc) {
  RigSetup s = setup;
  s.arbiter = ArbiterSettings{};
  s.arbiter.rule = GuidanceRule{kDdpgSource, ""};
  s.arbiter.tvc = tvc;
  s.arbiter.side_modulation = setup.arbiter.side_modulation;
  s.schedule.clear();
  s.open_loop.reset();
  s.sources.clear();
  return s;
}

}  // namespace

LandingEnv::LandingEnv(const RigSetup& setup, const RewardShaping& rsf, bool tvc,
                       bool engine_pulses)
    : rsf_(rsf), rig_(agent_only(setup, tvc)) {
  if (engine_pulses)
    engine_.emplace(setup.vehicle);
}

double LandingEnv::potential() const {
  const VehicleState& s = rig_.state();
  return rsf_.potential(normalise(exact_measurement(s)), s.foot_contact[0], s.foot_contact[1]);
}

Eigen::VectorXf LandingEnv::reset(std::uint64_t base_seed, std::uint64_t index) {
  touched_down_ = false;
  if (engine_)
    engine_->reset();
  return Policy::features(rig_.begin_episode(base_seed, index));
}

TrainingEnvironment::Score LandingEnv::score() const {
  const EpisodeResult r = rig_.record().result;
  return {r.fitness, r.outcome == Outcome::kLanded, outcome_name(r.outcome),
          r.miss_m + std::abs(r.td_vy_mps)};
}

EnvStep LandingEnv::step(const Eigen::VectorXf& action) {
  const VehicleConfig& v = rig_.setup().vehicle;
  // A non-finite action (a diverged network) flies nothing, rather than
  // falling back to the rig's PID.
  const bool finite = action.allFinite();
  const double fe = static_cast<double>(action[0]);
  const ActuatorCommand wanted =
      finite ? ActuatorCommand{engine_ ? engine_->extended_command(fe) : fe,
                               static_cast<double>(action[1]),
                               std::clamp(static_cast<double>(action[2]), -1.0, 1.0) *
                                   v.nozzle_max_angle_rad}
             : ActuatorCommand{};
  ActuatorCommand c;
  const StepObserver flown = [&c](const StepRecord& r) { c = r.command; };

  const double before = potential();
  const VehicleState& state = rig_.state();
  const NormalisedState last = normalise(exact_measurement(state));
  const bool airborne = !state.foot_contact[0] && !state.foot_contact[1];
  const Measurement& next = rig_.step({{kDdpgSource, wanted}}, flown);

  EnvStep out;
  out.features = Policy::features(next);
  out.reward =
      rsf_.step_reward(before, potential(), main_throttle(v, c.fe), side_power(v, c.fs), c.psi_rad);
  const VehicleState& now = rig_.state();
  if (airborne && (now.foot_contact[0] || now.foot_contact[1]) && !touched_down_) {
    touched_down_ = true;
    out.reward += rsf_.touchdown_reward(last);
  }
  if (rig_.done()) {
    out.done = true;
    const EpisodeResult r = rig_.record().result;
    out.terminal = r.outcome != Outcome::kTimeout;
    if (out.terminal)
      out.reward = rsf_.terminal_reward(r.outcome == Outcome::kLanded, r.fitness);
  }
  return out;
}

}  // namespace hydestoc
