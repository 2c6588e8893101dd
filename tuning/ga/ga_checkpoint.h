#pragma once

// The search's checkpoint: every finished evaluation, by individual, in
// DIR.partial/evaluations.csv, rewritten after each one, so that a killed
// search resumed (--resume) loses no finished work. Version 2 of the file
// adds the usage (a search of version 1 is not resumed: its header differs).

#include <cstdint>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "tuning/ga/ga.h"

namespace hydestoc {

/// Finished evaluations by id, kept in `file` after each one.
class GaEvaluationLog {
 public:
  /// With `resume`, reads back the file (where there is one) of a search
  /// with the same `fingerprint`; refuses (InputError) another search's, or
  /// a malformed one.
  GaEvaluationLog(std::filesystem::path file, std::uint64_t fingerprint, bool resume);
  std::optional<GaEvaluation> find(int id) const;
  /// Keeps `e` and rewrites the file; from any thread.
  void add(int id, const GaEvaluation& e);

 private:
  std::filesystem::path file_;
  std::string header_, text_;
  std::map<int, GaEvaluation> done_;
  mutable std::mutex mutex_;
};

}  // namespace hydestoc
