#pragma once

// What a finished search writes (run_ga, ga.h): individuals.csv,
// phases.csv, mapping.csv, best_rsf.yaml, generation_best/,
// best_policy.json and the fitness plot (config/FORMATS.md).

#include <filesystem>
#include <vector>

#include "tuning/ga/ga.h"

namespace hydestoc {

/// Writes them into `dir` (the search's staging folder, which holds the
/// trainings): `all`, every individual by id; `populations`, the ids of
/// each generation; `best`, the best one's id.
void write_ga_outputs(const std::filesystem::path& dir, const std::vector<Individual>& all,
                      const std::vector<std::vector<int>>& populations, int best);

}  // namespace hydestoc
