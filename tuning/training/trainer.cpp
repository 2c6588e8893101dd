#include "tuning/training/trainer.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>

#include "components/campaign/progress.h"
#include "components/ddpg/n_step_window.h"
#include "components/ddpg/policy.h"
#include "components/ddpg/replay_buffer.h"
#include "sim/base/fnv.h"
#include "sim/base/gnuplot.h"
#include "sim/base/input_error.h"
#include "sim/base/staged_dir.h"
#include "tuning/training/action_repeat.h"
#include "tuning/training/checkpoint.h"
#include "tuning/training/landing_env.h"

namespace hydestoc {
namespace {

/// Training and validation episodes draw from seeds of their own, so that
/// neither is a campaign's episode of the same seed.
constexpr std::uint64_t kTrainingSeedSalt = 0x7a1eed5eedULL;
constexpr std::uint64_t kValidationSeedSalt = 0x5eed0fa11da7e5ULL;
constexpr std::uint64_t kStandardisationSeedSalt = 77;
constexpr std::size_t kSuccessWindow = 100;

/// Mean and spread of the features under uniformly random actions.
void fit_standardisation(TrainingEnvironment& env, const TrainerSettings& s, std::int64_t steps,
                         Policy& policy) {
  Rng rng(stream_seed(s.seed, "standardisation"));
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(kPolicyStateSize);
  Eigen::VectorXd sq = Eigen::VectorXd::Zero(kPolicyStateSize);
  double n = 0.0;
  Eigen::VectorXf action(kPolicyActionSize);
  for (int e = 0; e < s.standardisation_episodes; ++e) {
    Eigen::VectorXf f =
        env.reset(mix_seed(s.seed, kStandardisationSeedSalt), static_cast<std::uint64_t>(e));
    for (std::int64_t k = 0; k < steps; ++k) {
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
  double error = 0.0;  ///< mean precision error
};

/// Whether validation `v` is better than the kept one by `keep`'s rule.
bool better(const Validation& v, const TrainingOutcome& kept, TrainerSettings::Keep keep) {
  // A mean fitness over N validations is a multiple of 1/N, summed in floating point.
  constexpr double kTie = 1e-9;
  if (keep == TrainerSettings::Keep::kFitness)
    return v.fitness > kept.best_validation_fitness;
  if (v.fitness > kept.best_validation_fitness + kTie)
    return true;
  return v.fitness > kept.best_validation_fitness - kTie && v.error < kept.best_validation_error;
}

Validation validate(TrainingEnvironment& env, DdpgAgent& agent, const Policy& policy,
                    const TrainerSettings& s) {
  Validation v;
  Eigen::MatrixXf z(kPolicyStateSize, 1);
  for (int e = 0; e < s.validation_episodes; ++e) {
    Eigen::VectorXf f = env.reset(mix_seed(s.seed, kValidationSeedSalt), std::uint64_t(e));
    for (;;) {
      z.col(0) = policy.standardised(f);
      const EnvStep step = env.step(agent.act(z).col(0));
      if (step.done)
        break;
      f = step.features;
    }
    v.fitness += env.score().fitness;
    v.error += env.score().precision_error;
    if (env.score().success)
      ++v.landed;
  }
  v.fitness /= s.validation_episodes;
  v.error /= s.validation_episodes;
  return v;
}

/// The agent's settings: with n-step transitions it bootstraps n steps ahead.
DdpgSettings agent_settings_for_n_step(const TrainerSettings& s) {
  DdpgSettings a = s.agent;
  a.gamma = std::pow(a.gamma, s.n_step);
  return a;
}

/// Everything that changes while training: what a checkpoint holds.
struct TrainingRun {
  TrainingRun(const TrainingJob& job, Rng& init)
      : agent(kPolicyStateSize, kPolicyActionSize, agent_settings_for_n_step(job.settings), init),
        replay(kPolicyStateSize, kPolicyActionSize,
               static_cast<std::int64_t>(job.settings.replay_capacity)),
        noise(kPolicyActionSize, job.settings.noise),
        explore(stream_seed(job.settings.seed, "explore")),
        sampling(stream_seed(job.settings.seed, "replay")) {}

  DdpgAgent agent;
  Policy policy;
  ReplayBuffer replay;
  OuNoise noise;
  Rng explore, sampling;
  std::uint64_t next_episode = 0;
  TrainingOutcome best;
  std::string recent;  ///< '1' landed / '0' not, the last kSuccessWindow episodes
  std::string train_csv =
      "episode,return,steps,outcome,fitness,landed_last_100,critic_loss,actor_loss,mean_q\n";
  std::string validation_csv = "episode,mean_fitness,landed,precision_error,kept\n";
};

void write_rng(CheckpointWriter& w, const Rng& rng) {
  for (std::uint64_t word : rng.state())
    w.u64(word);
}

Rng read_rng(CheckpointReader& r) {
  Rng::State state;
  for (std::uint64_t& word : state)
    word = r.u64();
  return Rng::from_state(state);
}

void save_checkpoint(TrainingRun& run, const std::filesystem::path& file,
                     std::uint64_t fingerprint) {
  CheckpointWriter w(fingerprint);
  w.u64(run.next_episode);
  w.f64(run.best.best_validation_fitness);
  w.u64(static_cast<std::uint64_t>(run.best.best_validation_landed));
  w.f64(run.best.best_validation_error);
  w.u64(run.best.best_episode);
  w.text(run.recent);
  w.text(run.train_csv);
  w.text(run.validation_csv);
  w.floats(run.policy.state_mean.data(), run.policy.state_mean.size());
  w.floats(run.policy.state_std.data(), run.policy.state_std.size());
  write_rng(w, run.explore);
  write_rng(w, run.sampling);
  w.vector(run.noise.state());
  DdpgAgent& a = run.agent;
  for (Mlp<float>* net : a.networks())
    w.network(*net);
  w.u64(a.updates());
  for (std::uint64_t word : a.noise_state())
    w.u64(word);
  for (Adam<float>* adam : a.optimisers()) {
    w.u64(static_cast<std::uint64_t>(adam->steps()));
    w.layers(adam->first_moments());
    w.layers(adam->second_moments());
  }
  w.replay(run.replay);
  w.save(file);
}

void load_checkpoint(TrainingRun& run, const std::filesystem::path& file,
                     std::uint64_t fingerprint) {
  CheckpointReader r(file, fingerprint);
  run.next_episode = r.u64();
  run.best.best_validation_fitness = r.f64();
  run.best.best_validation_landed = static_cast<int>(r.u64());
  run.best.best_validation_error = r.f64();
  run.best.best_episode = r.u64();
  run.recent = r.text();
  run.train_csv = r.text();
  run.validation_csv = r.text();
  r.floats(run.policy.state_mean.data(), run.policy.state_mean.size());
  r.floats(run.policy.state_std.data(), run.policy.state_std.size());
  run.explore = read_rng(r);
  run.sampling = read_rng(r);
  r.vector(run.noise.state());
  DdpgAgent& a = run.agent;
  for (Mlp<float>* net : a.networks())
    r.network(*net);
  const std::uint64_t updates = r.u64();
  a.restore(updates, read_rng(r).state());
  for (Adam<float>* adam : a.optimisers()) {
    adam->set_steps(static_cast<std::int64_t>(r.u64()));
    r.layers(adam->first_moments());
    r.layers(adam->second_moments());
  }
  r.replay(run.replay);
  r.finish();
}

/// The curve of a run: returns with their 20-episode moving mean and the
/// landing rate; validations with the kept policy's marked.
std::string learning_curve_script(int validation_episodes, std::uint64_t kept_episode) {
  return fmt::format(
      R"gp(# The learning curve of a hydestoc-train run (re-render: gnuplot learning_curve.gp).
set terminal pngcairo size 1000,800 font "sans,10"
set output "learning_curve.png"
set datafile separator ","
set key top left
set multiplot layout 2,1 title "DDPG training"
set xlabel "training episode"
set ylabel "episode return"
set y2label "landed, last 100 training episodes (%)"
set y2range [0:100]
set y2tics
set ytics nomirror
N = 20
array ring[N]
total = 0.0
moving_mean(x, i) = (k = int(i) % N + 1, total = total - (i >= N ? ring[k] : 0) + x, ring[k] = x, \
                     total / (i < N ? i + 1 : N))
plot "train.csv" skip 1 using 1:2 with points pt 7 ps 0.3 lc rgb "#999999" title "return", \
     "" skip 1 using 1:(moving_mean($2, $0)) with lines lw 2 lc rgb "#333333" title "return, mean of 20", \
     "" skip 1 using 1:($6*100) axes x1y2 with lines lw 2 lc rgb "#1f77b4" title "landed (%)"
set arrow 1 from {1}, graph 0 to {1}, graph 1 nohead dt 2 lw 2 lc rgb "black"
set label 1 "kept policy (episode {1})" at {1}, graph 0.08 offset 1,0
set ylabel "validation mean fitness (0..5)"
set yrange [0:5]
set y2label "validation landings (of {0})"
set y2range [0:{0}]
plot "validation.csv" skip 1 using 1:2 with linespoints lw 2 lc rgb "#d62728" title "mean fitness", \
     "" skip 1 using 1:3 axes x1y2 with linespoints lw 1 lc rgb "#2ca02c" title "landed"
unset multiplot
)gp",
      validation_episodes, kept_episode);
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

void validate_settings(const TrainerSettings& s) {
  const auto check = [](double v, double lo, double hi, const char* option) {
    if (!(v > lo && v <= hi))
      throw InputError(fmt::format("{}: expected a value in ({}, {}], got {}", option, lo, hi, v));
  };
  check(s.agent.actor_learning_rate, 0.0, 1.0, "--actor-lr");
  check(s.agent.critic_learning_rate, 0.0, 1.0, "--critic-lr");
  check(s.agent.tau, 0.0, 1.0, "--tau");
  if (!(s.agent.gamma >= 0.0 && s.agent.gamma < 1.0))
    throw InputError(fmt::format("--gamma: expected a value in [0, 1), got {}", s.agent.gamma));
  if (!(s.agent.huber_delta >= 0.0))
    throw InputError(fmt::format("--huber: expected 0 (squared loss) or a positive value, got {}",
                                 s.agent.huber_delta));
  if (!(s.reward_scale > 0.0))
    throw InputError(
        fmt::format("--reward-scale: expected a positive value, got {}", s.reward_scale));
  if (!(s.state_clip >= 0.0))
    throw InputError(
        fmt::format("--state-clip: expected 0 (none) or a positive value, got {}", s.state_clip));
  check(s.noise.theta, 0.0, 1.0, "--noise-theta");
  if (!(s.noise.sigma >= 0.0 && s.noise.sigma <= 10.0)) {
    throw InputError(
        fmt::format("--noise-sigma: expected a value in [0, 10], got {}", s.noise.sigma));
  }
  check_action_repeat(s.action_repeat, "--action-repeat");
  check_first_hold(s.first_hold, s.action_repeat, "--first-hold");
  if (s.n_step < 1 || s.n_step > 100 || s.n_step > agent_steps(s)) {
    throw InputError(
        fmt::format("--n-step: expected 1 to 100 and at most the agent's {} steps "
                    "per episode (--max-steps / --action-repeat), got {}",
                    agent_steps(s), s.n_step));
  }
  if (s.agent.batch < 1)
    throw InputError(fmt::format("--batch: expected at least 1, got {}", s.agent.batch));
  if (s.episodes == 0 || s.max_steps < 1 || s.validate_every == 0 || s.validation_episodes < 1) {
    throw InputError(
        "--episodes, --max-steps, --validate-every, --validation-episodes: expected at least 1");
  }
}

std::uint64_t training_fingerprint(const TrainingJob& job) {
  const TrainerSettings& s = job.settings;
  const DdpgSettings& a = s.agent;
  std::string text = fmt::format(
      "actor {} {} critic {} {} lr {:a} {:a} gamma {:a} tau {:a} batch {} init {:a} "
      "noise {} {:a} {:a} {:a} {:a} {:a} {:a} episodes {} steps {} seed {} replay {} "
      "standardisation {} huber {:a} reward-scale {:a} clip {:a} "
      "validation {} {} tvc {} set {} wind {} files {:016x} rsf {}",
      fmt::join(a.actor_hidden, ","), a.actor_activations.size(), fmt::join(a.critic_hidden, ","),
      a.critic_activations.size(), a.actor_learning_rate, a.critic_learning_rate, a.gamma, a.tau,
      a.batch, a.final_init, static_cast<int>(s.exploration), s.noise.theta, s.noise.sigma,
      s.noise.dt, s.noise.mu, s.shrink.keep, s.shrink.sigma, s.episodes, s.max_steps, s.seed,
      s.replay_capacity, s.standardisation_episodes, a.huber_delta, s.reward_scale, s.state_clip,
      s.validate_every, s.validation_episodes, s.tvc, job.setup.scenario_set,
      job.setup.wind.value_or("-"), job.config_digest, job.rsf.name);
  for (const Activation act : a.actor_activations)
    text += activation_name(act);
  for (const Activation act : a.critic_activations)
    text += activation_name(act);
  // Only when on, so that fingerprints from before TD3 and the modulation hold.
  if (a.twin_critics)
    text += fmt::format(" td3 {} {:a} {:a}", a.policy_delay, a.target_noise, a.target_noise_clip);
  if (job.setup.arbiter.side_modulation != SideModulation::kOff)
    text += fmt::format(" side {}", side_modulation_name(job.setup.arbiter.side_modulation));
  if (s.n_step != 1)
    text += fmt::format(" nstep {}", s.n_step);
  if (s.action_repeat != 1)
    text += fmt::format(" repeat {}", s.action_repeat);
  if (s.first_hold != 0)
    text += fmt::format(" first-hold {}", s.first_hold);
  if (s.engine_pulses)
    text += " pulses";
  if (s.keep == TrainerSettings::Keep::kPrecise)
    text += " keep-precise";
  if (job.rsf.landing_bonus != LandingBonus::kFlat)
    text += fmt::format(" bonus {}", landing_bonus_name(job.rsf.landing_bonus));
  if (job.rsf.touchdown_impact != 0.0)
    text += fmt::format(" impact {:a}", job.rsf.touchdown_impact);
  for (double w : job.rsf.weights)
    text += fmt::format(" {:a}", w);
  for (TermForm f : job.rsf.forms)
    text += f == TermForm::kSquare ? " sq" : " abs";
  return fnv1a64(text);
}

TrainingOutcome train(const TrainingJob& job) {
  LandingEnv env(job.setup, job.rsf, job.settings.tvc, job.settings.engine_pulses);
  return train(job, env);
}

std::int64_t agent_steps(const TrainerSettings& s) {
  return ActionSchedule{s.action_repeat, s.first_hold}.decisions(s.max_steps);
}

TrainingOutcome train(const TrainingJob& job, TrainingEnvironment& control_env) {
  const TrainerSettings& s = job.settings;
  validate_settings(s);
  ActionRepeat held(control_env, ActionSchedule{s.action_repeat, s.first_hold});
  TrainingEnvironment& env = s.action_repeat == 1 ? control_env : held;
  const std::int64_t max_steps = agent_steps(s);
  StagedDir out(job.dir, false, StagedDir::Staging::kResumable);
  const std::filesystem::path checkpoint = out.path() / "checkpoint.bin";
  if (out.resumed() && !job.resume) {
    throw InputError(fmt::format(
        "{}: holds an interrupted training; pass --resume to go on with it, or remove it",
        out.path().string()));
  }
  const std::uint64_t fingerprint = training_fingerprint(job);
  Rng init(stream_seed(s.seed, "actor-init"));
  TrainingRun run(job, init);
  run.policy.rsf = job.rsf.name;
  run.policy.seed = s.seed;
  run.policy.trained_by = job.trained_by;
  run.policy.state_clip = static_cast<float>(s.state_clip);
  run.policy.action_repeat = s.action_repeat;
  run.policy.first_hold = s.first_hold;
  run.policy.engine_pulses = s.engine_pulses;
  run.policy.config_digest = job.config_digest;
  run.policy.build = HYDESTOC_BUILD;
  if (job.resume && std::filesystem::exists(checkpoint)) {
    load_checkpoint(run, checkpoint, fingerprint);
    spdlog::info("{}: resuming after episode {} of {}", checkpoint.string(), run.next_episode,
                 s.episodes);
  } else {
    fit_standardisation(env, s, max_steps, run.policy);
  }

  ReplayBuffer::Batch batch(kPolicyStateSize, kPolicyActionSize, s.agent.batch);
  Eigen::MatrixXf z(kPolicyStateSize, 1);
  NStepWindow window(kPolicyStateSize, kPolicyActionSize, s.n_step, s.agent.gamma);
  Progress progress("training episodes", s.episodes, run.next_episode);
  for (std::uint64_t e = run.next_episode; e < s.episodes; ++e) {
    Eigen::VectorXf f = env.reset(mix_seed(s.seed, kTrainingSeedSalt), e);
    run.noise.reset();
    double ret = 0.0;
    DdpgUpdate last;
    std::int64_t k = 0;
    bool finished = false;
    for (; k < max_steps && !finished; ++k) {
      z.col(0) = run.policy.standardised(f);
      Eigen::VectorXf a = run.agent.act(z).col(0);
      if (s.exploration == TrainerSettings::Exploration::kShrink)
        shrink_and_perturb(a, s.shrink, run.explore);
      else
        a += run.noise.sample(run.explore);
      a = a.cwiseMax(-1.0f).cwiseMin(1.0f);
      const EnvStep step = env.step(a);
      const Eigen::VectorXf next = run.policy.standardised(step.features);
      window.add(z.col(0), a, step.reward * s.reward_scale, next, step.terminal,
                 step.done ? !step.terminal : k + 1 == max_steps, run.replay);
      ret += step.reward;
      if (run.replay.size() >= s.agent.batch) {
        run.replay.sample(run.sampling, batch);
        last = run.agent.update(batch);
      }
      finished = step.done;
      f = step.features;
    }
    const TrainingEnvironment::Score score = env.score();
    const bool landed = finished && score.success;
    run.recent.push_back(landed ? '1' : '0');
    if (run.recent.size() > kSuccessWindow)
      run.recent.erase(0, 1);
    const double success =
        static_cast<double>(std::count(run.recent.begin(), run.recent.end(), '1')) /
        static_cast<double>(run.recent.size());
    const std::string outcome = finished ? std::string(score.outcome) : "truncated";
    run.train_csv += fmt::format("{},{},{},{},{},{},{},{},{}\n", e, ret, k, outcome,
                                 finished ? score.fitness : 0.0, success, last.critic_loss,
                                 last.actor_loss, last.mean_q);
    run.next_episode = e + 1;
    if (run.next_episode % s.validate_every == 0 || run.next_episode == s.episodes) {
      const Validation v = validate(env, run.agent, run.policy, s);
      const bool kept = better(v, run.best, s.keep);
      run.validation_csv += fmt::format("{},{},{},{},{}\n", run.next_episode, v.fitness, v.landed,
                                        v.error, kept ? 1 : 0);
      if (kept) {
        run.best = {v.fitness, v.landed, v.error, run.next_episode};
        run.policy.actor = run.agent.actor();
        save_policy(run.policy, out.path() / "policy.json");
      }
      spdlog::info(
          "validation after {} episodes: mean fitness {:.2f}, {}/{} landed, precision error "
          "{:.3f} (kept: {:.2f}, {:.3f})",
          run.next_episode, v.fitness, v.landed, s.validation_episodes, v.error,
          run.best.best_validation_fitness, run.best.best_validation_error);
      write_file_atomically(out.path() / "train.csv", run.train_csv);
      write_file_atomically(out.path() / "validation.csv", run.validation_csv);
      if (run.next_episode < s.episodes)
        save_checkpoint(run, checkpoint, fingerprint);
    }
    progress.update(run.next_episode, fmt::format("return {:.1f}, landed {:.0f}% of the last {}",
                                                  ret, 100.0 * success, run.recent.size()));
  }
  render_gnuplot(out.path() / "learning_curve.gp",
                 learning_curve_script(s.validation_episodes, run.best.best_episode));
  std::filesystem::remove(checkpoint);
  out.commit();
  return run.best;
}

}  // namespace hydestoc
