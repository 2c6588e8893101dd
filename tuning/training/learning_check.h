#pragma once

// Whether the trainer learns, judged over several seeds rather than one: a
// single training run is exact only for its build and machine (any last-bit
// difference of a floating-point operation takes it down another path), so
// what holds on any x86-64 build is a pass rate. Each seed trains on the
// point mass (tuning/training/point_mass_env.h) and passes if its best validation
// reaches the bar; the learning test and hydestoc-learncheck both run this.

#include <cstdint>
#include <filesystem>
#include <vector>

#include "tuning/training/trainer.h"

namespace hydestoc {

/// A seed passes if its best validation lands at least `landed` of its
/// validation episodes with a mean fitness of at least `fitness`.
struct LearningBar {
  int landed = 18;
  double fitness = 0.9;
};

/// The training settings of the point-mass learning check: the small
/// profile's, with 32-32 networks, tau 0.01 and 400 episodes of 100 steps.
TrainerSettings point_mass_settings();

struct SeedResult {
  std::uint64_t seed = 0;
  TrainingOutcome outcome;
  bool passed = false;
};

/// Trains `s` on the point mass for seeds first_seed .. first_seed + seeds - 1,
/// `jobs` at a time (threads; the results do not depend on it), with the run
/// folders (seed-N: policy, train.csv, validation.csv, learning curve) under
/// `dir`, kept if `keep_runs`, else removed as each run ends. In seed order.
std::vector<SeedResult> check_point_mass_learning(const TrainerSettings& s,
                                                  std::uint64_t first_seed, int seeds, int jobs,
                                                  const std::filesystem::path& dir,
                                                  const LearningBar& bar, bool keep_runs);

}  // namespace hydestoc
