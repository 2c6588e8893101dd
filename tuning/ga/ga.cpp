#include "tuning/ga/ga.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "components/campaign/campaign.h"
#include "components/ddpg/ddpg_source.h"
#include "components/ddpg/policy.h"
#include "sim/actuators.h"
#include "sim/base/fnv.h"
#include "sim/base/input_error.h"
#include "sim/base/parallel_for.h"
#include "sim/base/staged_dir.h"
#include "tuning/ga/ga_checkpoint.h"
#include "tuning/ga/ga_genes.h"
#include "tuning/ga/ga_outputs.h"

namespace hydestoc {
namespace {

namespace fs = std::filesystem;
using namespace ga_genes;  // NOLINT: the chromosome's layout, in this file's terms

constexpr double kMaxWeight = 10.0;

/// Weights, forms (0 square, 1 abs), then the hyper-parameters.
using Genes = std::array<double, kGeneCount>;

/// The genes the operators act on: the hyper-parameters only when searched,
/// so that an RSF-only search draws exactly as it did before them.
std::size_t active_genes(const GaSettings& s) {
  return s.search_hyperparameters ? kGeneCount : kRsfGeneCount;
}

Genes genes_of(const Individual& ind) {
  Genes g{};
  for (std::size_t i = 0; i < kWeightCount; ++i)
    g[i] = ind.rsf.weights[i];
  for (std::size_t i = 0; i < kFormCount; ++i)
    g[kWeightCount + i] = ind.rsf.forms[i] == TermForm::kAbs ? 1.0 : 0.0;
  const Hyperparameters& h = ind.hyper;
  g[kRsfGeneCount + 0] = h.actor_lr;
  g[kRsfGeneCount + 1] = h.critic_lr;
  g[kRsfGeneCount + 2] = h.gamma;
  g[kRsfGeneCount + 3] = h.batch;
  return g;
}

Hyperparameters hyper_of(const Genes& g) {
  return {g[kRsfGeneCount + 0], g[kRsfGeneCount + 1], g[kRsfGeneCount + 2],
          static_cast<int>(g[kRsfGeneCount + 3])};
}

Hyperparameters hyper_of(const TrainerSettings& t) {
  return {t.agent.actor_learning_rate, t.agent.critic_learning_rate, t.agent.gamma, t.agent.batch};
}

/// Coefficients are one-decimal numbers in [0, kMaxWeight].
double coefficient(double w) {
  return std::clamp(std::round(w * 10.0) / 10.0, 0.0, kMaxWeight);
}

RewardShaping rsf_of(const Genes& g, const std::string& name) {
  RewardShaping r;
  r.name = name;
  for (std::size_t i = 0; i < kWeightCount; ++i)
    r.weights[i] = coefficient(g[i]);
  for (std::size_t i = 0; i < kFormCount; ++i)
    r.forms[i] = g[kWeightCount + i] >= 0.5 ? TermForm::kAbs : TermForm::kSquare;
  return r;
}

RewardShaping reference_rsf() {
  return load_reward_shaping(shipped_config_dir() / "rsf" / "reference.yaml");
}

/// The replication: the reference RSF with the training settings' values.
Genes reference_genes(const GaSettings& s) {
  Individual ind;
  ind.rsf = reference_rsf();
  ind.hyper = hyper_of(s.training);
  return genes_of(ind);
}

std::size_t pick(Rng& rng, std::size_t n) {
  return static_cast<std::size_t>(rng.next() % n);
}

/// One state term on (with its norm's weight), the action costs on or off.
std::vector<Genes> mapping_candidates(const GaSettings& s) {
  const Genes reference = reference_genes(s);
  std::vector<Genes> out;
  for (std::size_t term : {1, 2, 4, 5, 6, 7, 8, 9}) {  // x, y, vx, vy, theta, omega, legs
    for (bool actions : {true, false}) {
      Genes g = reference;
      std::fill(g.begin(), g.begin() + kWeightCount, 0.0);
      g[term] = 1.0;
      if (term == 1 || term == 2)
        g[kPos] = 1.0;
      if (term == 4 || term == 5)
        g[kVel] = 1.0;
      g[kMain] = g[kSide] = actions ? 1.0 : 0.0;
      out.push_back(g);
    }
  }
  return out;
}

Genes random_genes(const GaSettings& s, Rng& rng) {
  constexpr std::array<double, 4> kLadder{0.0, 0.5, 1.0, 2.0};
  Genes g = reference_genes(s);
  for (std::size_t i = 0; i < kWeightCount; ++i)
    g[i] = kLadder[pick(rng, kLadder.size())];
  for (std::size_t i = 0; i < kFormCount; ++i)
    g[kWeightCount + i] = rng.bernoulli(0.5) ? 1.0 : 0.0;
  if (s.search_hyperparameters) {
    for (std::size_t i = 0; i < kHyperCount; ++i)
      g[kRsfGeneCount + i] = kHyperLadders[i][pick(rng, kHyperLadders[i].size())];
  }
  return g;
}

/// A hyper-parameter gene moved one rung up or down its ladder (from the
/// rung nearest its value, in log scale: the rungs span decades).
double step_rung(std::size_t gene, double value, Rng& rng) {
  const auto& ladder = kHyperLadders[gene];
  std::size_t nearest = 0;
  for (std::size_t r = 1; r < ladder.size(); ++r) {
    if (std::abs(std::log(ladder[r] / value)) < std::abs(std::log(ladder[nearest] / value)))
      nearest = r;
  }
  const bool up = nearest == 0 || (nearest + 1 < ladder.size() && rng.bernoulli(0.5));
  return ladder[up ? nearest + 1 : nearest - 1];
}

/// Linear ranking: the best of n is drawn with weight n, the worst with 1.
std::size_t rank_select(std::size_t n, Rng& rng) {
  std::uint64_t ticket = rng.next() % (n * (n + 1) / 2);
  for (std::size_t r = 0; r < n; ++r) {
    const std::uint64_t weight = n - r;
    if (ticket < weight)
      return r;
    ticket -= weight;
  }
  return n - 1;
}

struct Offspring {
  Genes genes;
  std::string phase;
};

Offspring cross(const std::vector<Genes>& p, std::size_t n, Rng& rng) {
  Offspring o{p[0], ""};
  switch (pick(rng, 4)) {
    case 0: {
      const std::size_t cut = 1 + pick(rng, n - 1);
      std::copy(p[1].begin() + long(cut), p[1].begin() + long(n), o.genes.begin() + long(cut));
      o.phase = "one-point";
      break;
    }
    case 1: {
      std::size_t a = 1 + pick(rng, n - 1), b = 1 + pick(rng, n - 1);
      if (a > b)
        std::swap(a, b);
      std::copy(p[1].begin() + long(a), p[1].begin() + long(b), o.genes.begin() + long(a));
      o.phase = "two-point";
      break;
    }
    case 2:
      for (std::size_t i = 0; i < n; ++i)
        o.genes[i] = p[pick(rng, 3)][i];
      o.phase = "multi-parent";
      break;
    default:
      for (std::size_t i = 0; i < n; ++i)
        o.genes[i] = rng.bernoulli(0.5) ? p[0][i] : p[1][i];
      o.phase = "uniform";
  }
  return o;
}

void mutate(Offspring& o, bool hyper, Rng& rng) {
  Genes& g = o.genes;
  const std::size_t w = pick(rng, kWeightCount);
  switch (pick(rng, hyper ? 6 : 5)) {
    case 0:
      g[w] = rng.bernoulli(0.5) ? 2.0 * g[w] : 0.5 * g[w];
      o.phase += "+proportional";
      break;
    case 1: {
      std::vector<std::size_t> square;
      for (std::size_t i = 0; i < kFormCount; ++i) {
        if (g[kWeightCount + i] < 0.5)
          square.push_back(kWeightCount + i);
      }
      if (!square.empty())
        g[square[pick(rng, square.size())]] = 1.0;
      o.phase += "+order-reduction";
      break;
    }
    case 2:
      g[w] = std::clamp(g[w] + 0.1 * (static_cast<double>(pick(rng, 11)) - 5.0), 0.0, 2.0);
      o.phase += "+additive-limited";
      break;
    case 3:
      g[w] += rng.uniform(-1.0, 1.0);
      o.phase += "+additive-unlimited";
      break;
    case 4:
      g[kPos] *= rng.bernoulli(0.5) ? 2.0 : 0.5;
      o.phase += "+euclidean";
      break;
    default: {
      const std::size_t h = pick(rng, kHyperCount);
      g[kRsfGeneCount + h] = step_rung(h, g[kRsfGeneCount + h], rng);
      o.phase += "+hyper-step";
    }
  }
}

struct PolicyTest {
  double fitness = 0.0;  ///< mean potential-based fitness
  ActuatorUsage usage;
};

/// A policy flown alone on `n` seeded landings: its mean fitness and how it
/// uses each actuator while airborne.
PolicyTest test_policy(const GaJob& job, const fs::path& policy, std::uint64_t seed, int n) {
  RigSetup setup = job.setup;
  setup.sources[kDdpgSource] = policy_source_maker(load_policy(policy), setup.vehicle);
  setup.arbiter.rule = GuidanceRule{kDdpgSource, ""};
  LocalRig rig(setup);
  const VehicleConfig& v = setup.vehicle;
  PolicyTest t;
  ActuatorUsage& u = t.usage;
  double airborne = 0.0;
  const StepObserver usage = [&](const StepRecord& r) {
    if (r.state.foot_contact[0] || r.state.foot_contact[1])
      return;
    airborne += 1.0;
    u.main_throttle += main_throttle(v, r.command.fe);
    u.side_share += side_power(v, r.command.fs) > 0.0 ? 1.0 : 0.0;
    u.nozzle_deg += std::abs(r.command.psi_rad) * 180.0 / M_PI;
  };
  for (int e = 0; e < n; ++e)
    t.fitness += rig.run_episode(seed, static_cast<std::uint64_t>(e), usage).result.fitness;
  t.fitness /= n;
  if (airborne > 0.0) {
    u.main_throttle /= airborne;
    u.side_share /= airborne;
    u.nozzle_deg /= airborne;
  }
  return t;
}

std::uint64_t ga_fingerprint(const GaJob& job) {
  const GaSettings& s = job.settings;
  TrainingJob t;
  t.setup = job.setup;
  t.rsf = reference_rsf();
  t.settings = s.training;
  t.config_digest = job.config_digest;
  std::string text =
      fmt::format("{} {} {} {} {} {:a} {} {:a} {} {:016x}", s.population, s.generations, s.elite,
                  s.trainings, s.test_landings, s.elite_threshold, s.elite_landings,
                  s.mutation_probability, s.seed, training_fingerprint(t));
  // Only when on, so that an RSF-only search keeps its fingerprint.
  if (s.search_hyperparameters) {
    text += " hyper";
    for (const auto& ladder : kHyperLadders)
      text += fmt::format(" {:a}", fmt::join(ladder, ","));
  }
  return fnv1a64(text);
}

using Evaluation = GaEvaluation;

/// The seeds of an individual's trainings: from its id and the search's seed.
std::vector<std::uint64_t> training_seeds_of(const GaSettings& s, int id) {
  std::vector<std::uint64_t> seeds;
  for (int k = 0; k < s.trainings; ++k)
    seeds.push_back(mix_seed(mix_seed(s.seed, std::uint64_t(id)), std::uint64_t(k)));
  return seeds;
}

/// Evaluates what `todo` has not evaluated before (the log of a resumed
/// search has the rest) on the job's farm, or on `jobs` threads here; each
/// result lands in its own individual and is logged as it comes.
void evaluate_all(const GaJob& job, const fs::path& work, std::vector<Individual*> todo,
                  GaEvaluationLog& log) {
  const auto record = [](Individual& ind, const Evaluation& e) {
    ind.fitness_mean = e.mean;
    ind.fitness_std = e.spread;
    ind.usage = e.usage;
  };
  std::vector<Individual*> fresh;
  for (Individual* ind : todo) {
    ind->training_seeds = training_seeds_of(job.settings, ind->id);
    ind->evaluated = true;
    if (const auto done = log.find(ind->id)) {
      record(*ind, *done);
    } else {
      fresh.push_back(ind);
    }
  }
  const auto done = [&](std::size_t i, const Evaluation& e) {
    Individual& ind = *fresh[i];
    record(ind, e);
    log.add(ind.id, e);
    spdlog::info("individual {} ({}): fitness {:.3f} +- {:.3f}", ind.id, ind.phase,
                 ind.fitness_mean, ind.fitness_std);
  };
  if (job.farm) {
    job.farm(job, work, {fresh.begin(), fresh.end()}, done);
    return;
  }
  parallel_for(fresh.size(), job.jobs,
               [&](int, std::size_t i) { done(i, evaluate_individual(job, work, *fresh[i])); });
}

}  // namespace

GaEvaluation evaluate_individual(const GaJob& job, const fs::path& work, const Individual& ind) {
  const GaSettings& s = job.settings;
  const std::vector<std::uint64_t> seeds = training_seeds_of(s, ind.id);
  Evaluation e;
  std::vector<double> fitness;
  for (int k = 0; k < s.trainings; ++k) {
    TrainingJob t;
    t.setup = job.setup;
    t.rsf = ind.rsf;
    t.settings = s.training;
    t.settings.seed = seeds[std::size_t(k)];
    t.settings.agent.actor_learning_rate = ind.hyper.actor_lr;
    t.settings.agent.critic_learning_rate = ind.hyper.critic_lr;
    t.settings.agent.gamma = ind.hyper.gamma;
    t.settings.agent.batch = ind.hyper.batch;
    t.dir = work / "trainings" / fmt::format("individual-{}-training-{}", ind.id, k);
    t.trained_by = fmt::format("hydestoc-ga individual {} training {}", ind.id, k);
    if (s.search_hyperparameters)
      t.trained_by +=
          fmt::format(" (actor lr {}, critic lr {}, gamma {}, batch {})", ind.hyper.actor_lr,
                      ind.hyper.critic_lr, ind.hyper.gamma, ind.hyper.batch);
    t.config_digest = job.config_digest;
    t.resume = true;  // a training cut by a kill goes on from its checkpoint
    if (!fs::exists(t.dir / "policy.json"))
      train(t);
    PolicyTest test =
        test_policy(job, t.dir / "policy.json", mix_seed(s.seed, 0x7e57), s.test_landings);
    if (test.fitness >= s.elite_threshold)
      test = test_policy(job, t.dir / "policy.json", mix_seed(s.seed, 0xe117e), s.elite_landings);
    if (k == 0)
      e.usage = test.usage;
    fitness.push_back(test.fitness);
  }
  e.mean = std::accumulate(fitness.begin(), fitness.end(), 0.0) / double(fitness.size());
  double var = 0.0;
  for (double f : fitness)
    var += (f - e.mean) * (f - e.mean) / double(fitness.size());
  e.spread = std::sqrt(var);
  return e;
}

GaSettings ga_preset(const std::string& name) {
  GaSettings s;
  s.training = trainer_profile("small");
  if (name == "tiny") {
    s.population = 4;
    s.generations = 2;
    s.elite = 1;
    s.test_landings = 2;
    s.elite_landings = 2;
    s.training.agent.actor_hidden = {16, 16};
    s.training.agent.critic_hidden = {16, 16};
    s.training.episodes = 3;
    s.training.max_steps = 60;
    s.training.standardisation_episodes = 1;
    s.training.validate_every = 3;
    s.training.validation_episodes = 1;
    return s;
  }
  if (name == "small") {
    s.population = 12;
    s.generations = 4;
    s.training.episodes = 600;
    s.training.agent.tau = 0.005;
    s.training.validation_episodes = 10;
    return s;
  }
  if (name == "paper") {
    s.population = 70;
    s.generations = 15;
    s.elite = 7;
    s.trainings = 5;
    s.training.episodes = 500;
    s.training.agent.actor_learning_rate = 1e-3;  // the HYDESTOC group's rates
    s.training.agent.critic_learning_rate = 1e-2;
    s.training.tvc = false;           // they trained the GA individuals with the nozzle off
    s.search_hyperparameters = true;  // the study searches the RSF and the networks' settings
    return s;
  }
  throw InputError(fmt::format("--preset: expected tiny, small or paper, got '{}'", name));
}

GaResult run_ga(const GaJob& job) {
  const GaSettings& s = job.settings;
  if (s.population < 2 || s.generations < 1 || s.elite < 0 || s.elite >= s.population ||
      s.trainings < 1 || s.test_landings < 1 || s.elite_landings < 1)
    throw InputError(
        "the search's sizes: expected population >= 2, 0 <= elite < population, "
        "and at least 1 generation, training and test landing");
  validate_settings(s.training);
  StagedDir out(job.dir, false, StagedDir::Staging::kResumable);
  if (out.resumed() && !job.resume) {
    throw InputError(
        fmt::format("{}: holds an interrupted search; pass --resume to go on with it, or remove it",
                    out.path().string()));
  }
  GaEvaluationLog log(out.path() / "evaluations.csv", ga_fingerprint(job), job.resume);

  std::vector<Individual> all;
  const auto add = [&](const Genes& g, int generation, std::string phase,
                       std::vector<int> parents) {
    Individual i;
    i.id = static_cast<int>(all.size());
    i.generation = generation;
    i.phase = std::move(phase);
    i.parents = std::move(parents);
    i.rsf = rsf_of(g, fmt::format("ga-{}", i.id));
    i.hyper = hyper_of(g);
    all.push_back(i);
  };
  // Generation 0: the replication, the mapping candidates, random ones.
  Rng seeding(stream_seed(s.seed, "ga-generation-0"));
  add(reference_genes(s), 0, "replication", {});
  for (const Genes& g : mapping_candidates(s)) {
    if (static_cast<int>(all.size()) < s.population)
      add(g, 0, "mapping", {});
  }
  while (static_cast<int>(all.size()) < s.population)
    add(random_genes(s, seeding), 0, "random", {});
  std::vector<int> current(all.size());
  std::iota(current.begin(), current.end(), 0);
  std::vector<std::vector<int>> populations;  ///< the ids of each generation

  for (int gen = 0;; ++gen) {
    std::vector<Individual*> todo;
    for (int id : current) {
      if (!all[std::size_t(id)].evaluated)
        todo.push_back(&all[std::size_t(id)]);
    }
    spdlog::info("generation {} of {}: evaluating {} individuals", gen + 1, s.generations,
                 todo.size());
    evaluate_all(job, out.path(), todo, log);
    populations.push_back(current);
    if (gen + 1 == s.generations)
      break;
    // Ids, not pointers: adding offspring grows `all`.
    std::vector<int> ranked = current;
    std::stable_sort(ranked.begin(), ranked.end(), [&](int a, int b) {
      return all[std::size_t(a)].fitness_mean > all[std::size_t(b)].fitness_mean;
    });
    Rng rng(stream_seed(s.seed, fmt::format("ga-generation-{}", gen + 1)));
    std::vector<int> next(ranked.begin(), ranked.begin() + s.elite);  // elitism: kept as they are
    while (static_cast<int>(next.size()) < s.population) {
      std::vector<int> parents;
      std::vector<Genes> genes;
      for (int p = 0; p < 3; ++p) {
        parents.push_back(ranked[rank_select(ranked.size(), rng)]);
        genes.push_back(genes_of(all[std::size_t(parents.back())]));
      }
      Offspring o = cross(genes, active_genes(s), rng);
      if (rng.bernoulli(s.mutation_probability))
        mutate(o, s.search_hyperparameters, rng);
      if (o.phase.rfind("multi-parent", 0) != 0)
        parents.pop_back();
      add(o.genes, gen + 1, o.phase, parents);
      next.push_back(all.back().id);
    }
    current = next;
  }

  GaResult result;
  result.individuals = all;
  for (const Individual& i : all) {
    if (i.fitness_mean > all[std::size_t(result.best)].fitness_mean)
      result.best = i.id;
  }
  write_ga_outputs(out.path(), all, populations, result.best);
  fs::remove(out.path() / "evaluations.csv");
  out.commit();
  return result;
}

}  // namespace hydestoc
