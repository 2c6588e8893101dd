#pragma once

// Cross-validation of trained agents against reward-shaping functions
// (method.md §3): every policy flies the same seeded test landings, noise
// free, and each cell scores them under one RSF (the mean episode return
// that RSF gives, its terminal +-10 included). A policy's flights do not
// depend on the RSF that scores them, so its potential-based fitness is one
// number per agent; the best agent is the one with the highest. Returns
// under different RSFs have different scales, so the best RSF for an agent
// is the column where the agent stands highest against the other agents
// (its z-score in the column).

#include <filesystem>
#include <string>
#include <vector>

#include "components/rig/local_rig.h"

namespace hydestoc {

struct CrossvalOptions {
  std::vector<std::filesystem::path> policies, rsfs;
  int landings = 150;
  std::uint64_t seed = 1;
  bool tvc = true;
};

struct CrossvalResult {
  std::vector<std::string> agents, rsfs;         ///< names (file stems)
  std::vector<std::vector<double>> mean_return;  ///< [agent][rsf]
  std::vector<double> fitness;                   ///< mean potential-based fitness per agent
  std::vector<int> landed;                       ///< per agent
  /// Per agent, the mean over its test landings of miss + |td_vy| (m, m/s):
  /// what tells apart agents whose fitness is saturated.
  std::vector<double> precision_error;
  std::size_t best_agent = 0;
  std::vector<std::size_t> best_rsf;  ///< per agent
};

/// The base seed of the test landings of `seed`, apart from campaigns'
/// seeds: landing e is drawn as the rig's episode e of that base seed.
std::uint64_t crossval_landing_seed(std::uint64_t seed);

/// Refuses an empty list, an unreadable policy or RSF, or landings < 1.
CrossvalResult run_crossval(const RigSetup& setup, const CrossvalOptions& options);

/// Writes DIR/crossval.csv, DIR/crossval.txt and DIR/crossval_heatmap.png.
void write_crossval(const CrossvalResult& result, const std::filesystem::path& dir, bool replace);

std::string crossval_text(const CrossvalResult& result);

}  // namespace hydestoc
