#include "tuning/trainer.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>

#include "components/ddpg/policy.h"
#include "components/ddpg/replay_buffer.h"
#include "components/rig/progress.h"
#include "sim/base/input_error.h"
#include "sim/base/staged_dir.h"
#include "tuning/landing_env.h"

namespace hydestoc {
namespace {

/// Validation episodes draw from their own seed, never from training's.
constexpr std::uint64_t kValidationSeedSalt = 0x5eed0fa11da7e5ULL;

Eigen::VectorXf standardised(const Eigen::VectorXf& f, const Policy& p) {
  Eigen::VectorXf z(f.size());
  for (Eigen::Index i = 0; i < f.size(); ++i)
    z[i] = (f[i] - p.state_mean[i]) / p.state_std[i];
  return z;
}

/// Mean and spread of the features under uniformly random actions.
void fit_standardisation(LandingEnv& env, const TrainerSettings& s, Policy& policy) {
  Rng rng(stream_seed(s.seed, "standardisation"));
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(kPolicyStateSize);
  Eigen::VectorXd sq = Eigen::VectorXd::Zero(kPolicyStateSize);
  double n = 0.0;
  Eigen::VectorXf action(kPolicyActionSize);
  for (int e = 0; e < s.standardisation_episodes; ++e) {
    Eigen::VectorXf f = env.reset(mix_seed(s.seed, 77), static_cast<std::uint64_t>(e));
    for (std::int64_t k = 0; k < s.max_steps; ++k) {
      const Eigen::VectorXd d = f.cast<double>();
      sum += d;
      sq += d.cwiseProduct(d);
      n += 1.0;
      for (int i = 0; i < kPolicyActionSize; ++i)
        action[i] = float(rng.uniform(-1.0, 1.0));
      const EnvStep step = env.step(action);
      if (step.done)
        break;
      f = step.features;
    }
  }
  for (int i = 0; i < kPolicyStateSize; ++i) {
    const double mean = sum[i] / n;
    const double var = std::max(0.0, sq[i] / n - mean * mean);
    policy.state_mean[i] = float(mean);
    policy.state_std[i] = float(std::max(std::sqrt(var), 1e-3));
  }
}

struct Validation {
  double fitness = 0.0;
  int landed = 0;
};

Validation validate(LandingEnv& env, DdpgAgent& agent, const Policy& policy,
                    const TrainerSettings& s) {
  Validation v;
  Eigen::MatrixXf z(kPolicyStateSize, 1);
  for (int e = 0; e < s.validation_episodes; ++e) {
    Eigen::VectorXf f = env.reset(mix_seed(s.seed, kValidationSeedSalt), std::uint64_t(e));
    for (;;) {
      z.col(0) = standardised(f, policy);
      const EnvStep step = env.step(agent.act(z).col(0));
      if (step.done)
        break;
      f = step.features;
    }
    v.fitness += env.result().fitness;
    if (env.result().outcome == Outcome::kLanded)
      ++v.landed;
  }
  v.fitness /= s.validation_episodes;
  return v;
}

}  // namespace

TrainerSettings trainer_profile(const std::string& name) {
  TrainerSettings s;
  if (name == "small")
    return s;
  if (name == "paper") {
    s.agent.actor_hidden = {400, 300};
    s.agent.actor_activations = {Activation::kRelu, Activation::kSigmoid};
    s.agent.critic_hidden = {400, 300};
    s.agent.critic_activations = {Activation::kRelu, Activation::kSigmoid};
    s.agent.batch = 100;
    s.noise = OuSettings{0.2, 0.4, 1.0, 0.0};
    return s;
  }
  throw InputError(fmt::format("--profile: expected small or paper, got '{}'", name));
}

TrainingOutcome train(const RigSetup& setup, const RewardShaping& rsf, const TrainerSettings& s,
                      const std::filesystem::path& dir, const std::string& trained_by) {
  StagedDir out(dir, false);
  LandingEnv env(setup, rsf, s.tvc);
  Rng init(stream_seed(s.seed, "actor-init"));
  Rng explore(stream_seed(s.seed, "explore"));
  Rng sampling(stream_seed(s.seed, "replay"));
  DdpgAgent agent(kPolicyStateSize, kPolicyActionSize, s.agent, init);
  Policy policy;
  policy.rsf = rsf.name;
  policy.seed = s.seed;
  policy.trained_by = trained_by;
  fit_standardisation(env, s, policy);

  ReplayBuffer replay(kPolicyStateSize, kPolicyActionSize,
                      static_cast<std::int64_t>(s.replay_capacity));
  ReplayBuffer::Batch batch(kPolicyStateSize, kPolicyActionSize, s.agent.batch);
  OuNoise noise(kPolicyActionSize, s.noise);
  Eigen::MatrixXf z(kPolicyStateSize, 1);
  std::string train_csv = "episode,return,steps,outcome,fitness,critic_loss,actor_loss,mean_q\n";
  std::string validation_csv = "episode,mean_fitness,landed\n";
  TrainingOutcome best;
  Progress progress("training episodes", s.episodes);
  std::uint64_t landed_recent = 0;
  for (std::uint64_t e = 0; e < s.episodes; ++e) {
    Eigen::VectorXf f = env.reset(s.seed, e);
    noise.reset();
    double ret = 0.0;
    DdpgUpdate last;
    std::int64_t k = 0;
    bool finished = false;
    for (; k < s.max_steps && !finished; ++k) {
      z.col(0) = standardised(f, policy);
      Eigen::VectorXf a = agent.act(z).col(0) + noise.sample(explore);
      a = a.cwiseMax(-1.0f).cwiseMin(1.0f);
      const EnvStep step = env.step(a);
      const Eigen::VectorXf next = standardised(step.features, policy);
      replay.add(z.col(0), a, float(step.reward), next, step.terminal);
      ret += step.reward;
      if (replay.size() >= s.agent.batch) {
        replay.sample(sampling, batch);
        last = agent.update(batch);
      }
      finished = step.done;
      f = step.features;
    }
    const EpisodeResult& r = env.result();
    const std::string outcome = finished ? std::string(outcome_name(r.outcome)) : "truncated";
    if (finished && r.outcome == Outcome::kLanded)
      ++landed_recent;
    train_csv +=
        fmt::format("{},{},{},{},{},{},{},{}\n", e, ret, k, outcome, finished ? r.fitness : 0.0,
                    last.critic_loss, last.actor_loss, last.mean_q);
    if ((e + 1) % s.validate_every == 0 || e + 1 == s.episodes) {
      const Validation v = validate(env, agent, policy, s);
      validation_csv += fmt::format("{},{},{}\n", e + 1, v.fitness, v.landed);
      if (v.fitness > best.best_validation_fitness) {
        best.best_validation_fitness = v.fitness;
        best.best_episode = e + 1;
        policy.actor = agent.actor();
        save_policy(policy, out.path() / "policy.json");
      }
      spdlog::info("validation after {} episodes: mean fitness {:.2f}, {}/{} landed", e + 1,
                   v.fitness, v.landed, s.validation_episodes);
    }
    progress.update(e + 1, fmt::format("return {:.1f}, {} landed so far", ret, landed_recent));
  }
  write_file_atomically(out.path() / "train.csv", train_csv);
  write_file_atomically(out.path() / "validation.csv", validation_csv);
  out.commit();
  return best;
}

}  // namespace hydestoc
