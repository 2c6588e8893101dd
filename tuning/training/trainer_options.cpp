#include "tuning/training/trainer_options.h"

#include "components/ddpg/policy.h"

namespace hydestoc {

void add_trainer_overrides(CLI::App& app, TrainerOverrides& o) {
  app.add_option("--algorithm", o.algorithm,
                 "ddpg, or td3 (twin critics, policy delay 2, target smoothing 0.2 clipped at 0.5)")
      ->check(CLI::IsMember({"ddpg", "td3"}))
      ->capture_default_str();
  app.add_option("--actor-lr", o.actor_lr, "actor learning rate (default: the profile's)");
  app.add_option("--critic-lr", o.critic_lr, "critic learning rate (default: the profile's)");
  app.add_option("--tau", o.tau, "soft-update rate of the targets (default: the profile's)");
  app.add_option("--gamma", o.gamma, "discount (default: the profile's)");
  app.add_option("--huber", o.huber,
                 "critic Huber delta; 0: squared loss (default: the profile's)");
  app.add_option("--reward-scale", o.reward_scale, "stored rewards times this (default: 1)");
  app.add_option("--state-clip", o.state_clip,
                 "standardised state clipped to +-this; 0: none (default: the profile's)");
  app.add_option("--batch", o.batch, "minibatch size (default: the profile's)");
  app.add_option("--n-step", o.n_step,
                 "transitions of n steps (critic bootstraps with gamma^n; default: 1)");
  app.add_option("--action-repeat", o.action_repeat,
                 "control steps each agent action is flown for (default: 1)");
  app.add_option("--first-hold", o.first_hold,
                 "control steps the first action is flown for: 1 to the action repeat, or 0 "
                 "(the default) for the action repeat; 1 takes a new action on the first state "
                 "the start has moved");
  app.add_option("--below-minimum", o.below_minimum,
                 "the agent's fe <= 0: off (the engine off) or pulses (of the minimum throttle, "
                 "mean throttle offset + gain*fe)")
      ->capture_default_str();
  app.add_option("--keep", o.keep,
                 "the validation whose policy is kept: fitness (the best mean fitness, the first "
                 "if tied) or precise (of those tied, the lowest mean miss + |td_vy|)")
      ->check(CLI::IsMember({"fitness", "precise"}))
      ->capture_default_str();
  app.add_option("--noise-sigma", o.noise_sigma, "OU exploration sigma (default: the profile's)");
  app.add_option("--noise-theta", o.noise_theta, "OU exploration theta (default: the profile's)");
}

void apply_trainer_overrides(const TrainerOverrides& o, TrainerSettings& s) {
  if (o.algorithm == "td3")
    s.agent = td3(s.agent);
  s.agent.actor_learning_rate = o.actor_lr.value_or(s.agent.actor_learning_rate);
  s.agent.critic_learning_rate = o.critic_lr.value_or(s.agent.critic_learning_rate);
  s.agent.tau = o.tau.value_or(s.agent.tau);
  s.agent.gamma = o.gamma.value_or(s.agent.gamma);
  s.agent.huber_delta = o.huber.value_or(s.agent.huber_delta);
  s.agent.batch = o.batch.value_or(s.agent.batch);
  s.n_step = o.n_step.value_or(s.n_step);
  s.action_repeat = o.action_repeat.value_or(s.action_repeat);
  s.first_hold = o.first_hold.value_or(s.first_hold);
  s.engine_pulses = parse_below_minimum(o.below_minimum, "--below-minimum");
  if (o.keep == "precise")
    s.keep = TrainerSettings::Keep::kPrecise;
  s.reward_scale = o.reward_scale.value_or(s.reward_scale);
  s.state_clip = o.state_clip.value_or(s.state_clip);
  s.noise.sigma = o.noise_sigma.value_or(s.noise.sigma);
  s.noise.theta = o.noise_theta.value_or(s.noise.theta);
}

}  // namespace hydestoc
