#pragma once

// Work farmed to the ranks of an MPI job (`mpirun -np N TOOL ...`, Open
// MPI): rank 0 hands each task to the next free rank of 1..N-1 and runs one
// task at a time itself beside them; those serve until rank 0 says stop.
// The farm moves bytes: what a task and its answer hold is its tool's
// (hydestoc-ga's evaluations: tuning/ga/ga_farm.h). Here, in the campaign
// layer, so that a campaign's tools can farm their work as the GA does.
// Built only with MPI (HYDESTOC_MPI, where MPI is found), which defines
// HYDESTOC_WITH_MPI for the code that uses it.

#include <cstddef>
#include <functional>
#include <string>

namespace hydestoc {

/// MPI_Init on construction, MPI_Finalize on destruction, if the process
/// was started by mpirun (else one rank, no MPI); one per process.
class MpiFarm {
 public:
  /// A task or an answer as it travels: its bytes.
  using Message = std::string;

  MpiFarm(int* argc, char*** argv);
  ~MpiFarm();
  MpiFarm(const MpiFarm&) = delete;
  MpiFarm& operator=(const MpiFarm&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Rank 0: runs tasks 0..count-1. Each other rank is sent `task(i)` of
  /// the next task, and its answer comes to `done(i, answer)`; this rank
  /// runs the next one itself as `here(i)` (on a thread of its own, beside
  /// the farm) and its answer comes to `done` likewise. `done` runs on the
  /// caller's thread; a failure of `here` is rethrown.
  void farm(std::size_t count, const std::function<Message(std::size_t)>& task,
            const std::function<Message(std::size_t)>& here,
            const std::function<void(std::size_t, const Message&)>& done) const;
  /// Ranks > 0: answers each task rank 0 sends with `answer(task)` until it
  /// says stop.
  void serve(const std::function<Message(const Message&)>& answer) const;
  /// Rank 0 at the end of its work: the other ranks stop serving.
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
