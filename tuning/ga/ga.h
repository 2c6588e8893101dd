#pragma once

// The PbGA reward-shaping search (method.md §2) over the RSF chromosome:
// 13 one-decimal coefficients and 6 form genes. Generation 0 holds the
// replication (the reference RSF), the mapping candidates (one state term
// on at a time, the action costs on or off) and random individuals; each
// later generation keeps its elite and fills up with offspring of
// rank-selected parents, crossed over (one-point, two-point, multi-parent,
// uniform) and mutated (proportional x2/÷2, order reduction square -> abs,
// additive limited/unlimited, Euclidean weight). An individual is trained
// `trainings` times (recorded seeds) and tested on `test_landings` seeded
// landings; its fitness is the mean potential-based score (0..5), and one
// of fitness >= elite_threshold is re-tested on an MC of elite_landings.
//
// With search_hyperparameters the chromosome carries four more genes, the
// study's network hyper-parameters (method.md §2): the actor's and the
// critic's learning rates, the discount and the batch size, each a value of
// a ladder around the profile's (kHyperLadders); the replication and the
// mapping candidates keep the training settings' own, random individuals
// draw from the ladders, crossover carries them like any gene and a
// mutation may step one to a neighbouring rung. Without it every individual
// trains with the settings' values and the search is the RSF search alone,
// draw for draw as before.
//
// Everything random comes from streams of the search's seed, and each
// evaluation depends only on its individual, so the search gives the same
// individuals for any --jobs, and a killed run resumed from its checkpoint
// (every finished evaluation, in DIR.partial/evaluations.csv) loses no
// finished work and reaches the same final population.

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "components/ddpg/reward_shaping.h"
#include "components/rig/local_rig.h"
#include "tuning/training/trainer.h"

namespace hydestoc {

/// What an individual trains with beyond its RSF.
struct Hyperparameters {
  double actor_lr = 0.0;
  double critic_lr = 0.0;
  double gamma = 0.0;
  int batch = 0;
};

/// The rungs a hyper-parameter gene takes (actor lr, critic lr, gamma, batch).
inline constexpr std::array<std::array<double, 4>, 4> kHyperLadders{{{3e-5, 1e-4, 3e-4, 1e-3},
                                                                     {3e-4, 1e-3, 3e-3, 1e-2},
                                                                     {0.95, 0.98, 0.99, 0.995},
                                                                     {32, 64, 100, 128}}};

/// How an agent used its actuators over test landings' airborne steps: the
/// mean main-engine throttle, the share of steps the side thrusters fire,
/// the mean nozzle angle (deg).
struct ActuatorUsage {
  double main_throttle = 0.0, side_share = 0.0, nozzle_deg = 0.0;
};

struct GaSettings {
  int population = 8;
  int generations = 3;
  int elite = 2;  ///< kept unchanged into the next generation
  int trainings = 1;
  int test_landings = 10;
  double elite_threshold = 4.0;
  int elite_landings = 10;
  double mutation_probability = 0.5;  ///< per offspring
  bool search_hyperparameters = false;
  std::uint64_t seed = 1;
  TrainerSettings training;  ///< its seed is replaced per training
};

/// "tiny" (tests: the machinery in seconds), "small" (within an hour on
/// this machine), "paper" (the study's 70 x 15, 5 trainings); else refused.
GaSettings ga_preset(const std::string& name);

struct Individual {
  int id = 0;
  int generation = 0;
  std::string phase;  ///< replication, mapping, random, elite, crossover kind + mutation
  std::vector<int> parents;
  RewardShaping rsf;
  Hyperparameters hyper;
  std::vector<std::uint64_t> training_seeds;
  double fitness_mean = 0.0;  ///< mean over the trainings
  double fitness_std = 0.0;   ///< spread over the trainings
  ActuatorUsage usage;        ///< of its first training's agent
  bool evaluated = false;
};

/// What an evaluation found: the fitness over the trainings, the actuator
/// usage of the first.
struct GaEvaluation {
  double mean = 0.0, spread = 0.0;
  ActuatorUsage usage;
};

struct GaJob;
/// Evaluates `todo` (their trainings under `work`), calling `done(i, e)` for
/// todo[i] as each finishes, on the caller's thread or any; the results
/// depend only on each individual, so any farm gives the same search.
using GaFarm = std::function<void(
    const GaJob& job, const std::filesystem::path& work, const std::vector<const Individual*>& todo,
    const std::function<void(std::size_t, const GaEvaluation&)>& done)>;

struct GaJob {
  RigSetup setup;
  GaSettings settings;
  std::filesystem::path dir;  ///< written as DIR.partial, renamed at the end
  std::uint64_t config_digest = 0;
  int jobs = 1;
  bool resume = false;
  /// Where evaluations run: empty, on `jobs` threads here; else this (MPI
  /// ranks: ga_farm.h).
  GaFarm farm;
};

/// Trains `individual` `trainings` times (its seeds from its id and the
/// search's seed; checkpoints under `work`/trainings) and tests each agent:
/// a function of the individual and the job alone.
GaEvaluation evaluate_individual(const GaJob& job, const std::filesystem::path& work,
                                 const Individual& individual);

struct GaResult {
  std::vector<Individual> individuals;  ///< every one evaluated, by id
  int best = 0;                         ///< id of the best
};

/// Writes DIR/individuals.csv, DIR/phases.csv, DIR/mapping.csv,
/// DIR/best_rsf.yaml, DIR/best_policy.json and DIR/fitness_by_generation.png.
GaResult run_ga(const GaJob& job);

/// The genes as one-decimal coefficients and forms (what operators act on).
std::string rsf_yaml(const RewardShaping& rsf);

}  // namespace hydestoc
