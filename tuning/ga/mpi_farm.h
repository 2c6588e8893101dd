#pragma once

// The GA's evaluations farmed to the ranks of an MPI job (`mpirun -np N
// hydestoc-ga ...`, Open MPI): rank 0 runs the search, evaluates one
// individual at a time itself and hands each other one to the next free rank
// of 1..N-1; those serve until rank 0 says stop. Each evaluation depends only
// on its individual (ga.h), so the search is the one `--jobs` gives, on
// identical builds and CPUs. The ranks share the search folder (one host, or
// a shared file system): each training checkpoints there and rank 0 logs each
// finished evaluation, so a job that loses a rank (Open MPI aborts it) is
// resumed with --resume losing no finished training.

#include <filesystem>

#include "tuning/ga/ga.h"

namespace hydestoc {

/// MPI_Init on construction, MPI_Finalize on destruction, if the process
/// was started by mpirun (else one rank, no MPI); one per process.
class MpiFarm {
 public:
  MpiFarm(int* argc, char*** argv);
  ~MpiFarm();
  MpiFarm(const MpiFarm&) = delete;
  MpiFarm& operator=(const MpiFarm&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Rank 0: what GaJob::farm calls.
  void evaluate(const GaJob& job, const std::filesystem::path& work,
                const std::vector<const Individual*>& todo,
                const std::function<void(std::size_t, const GaEvaluation&)>& done) const;
  /// Ranks > 0: evaluates what rank 0 sends until it says stop.
  void serve(const GaJob& job) const;
  /// Rank 0 at the end of the search: the other ranks stop serving.
  void stop_workers() const;
  /// Ends the whole job with `status` (a rank that failed: the others
  /// would wait for it for ever).
  [[noreturn]] void abort(int status) const;

 private:
  bool initialised_ = false;
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace hydestoc
