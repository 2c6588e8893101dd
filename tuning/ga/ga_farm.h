#pragma once

// The GA's evaluations farmed to the ranks of an MPI job (`mpirun -np N
// hydestoc-ga ...`, Open MPI; components/campaign/mpi_farm.h): rank 0 runs
// the search, evaluates one individual at a time itself and hands each
// other one to the next free rank of 1..N-1; those serve until rank 0 says
// stop. Each evaluation depends only on its individual (ga.h), so the
// search is the one `--jobs` gives, on identical builds and CPUs. The ranks
// share the search folder (one host, or a shared file system): each
// training checkpoints there and rank 0 logs each finished evaluation, so a
// job that loses a rank (Open MPI aborts it) is resumed with --resume
// losing no finished training.

#include <cstddef>
#include <filesystem>
#include <functional>
#include <vector>

#include "components/campaign/mpi_farm.h"
#include "tuning/ga/ga.h"

namespace hydestoc {

/// Rank 0: what GaJob::farm calls, over the ranks of `mpi`.
void farm_evaluations(const MpiFarm& mpi, const GaJob& job, const std::filesystem::path& work,
                      const std::vector<const Individual*>& todo,
                      const std::function<void(std::size_t, const GaEvaluation&)>& done);
/// Ranks > 0: evaluates what rank 0 sends until it says stop.
void serve_evaluations(const MpiFarm& mpi, const GaJob& job);

}  // namespace hydestoc
