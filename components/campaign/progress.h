#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace hydestoc {

/// Logs progress of long work at most once a second, and at the end:
/// "label: done/total (pct), rate/s, about N s left, <detail>".
class Progress {
 public:
  /// `already` of `total` were done before (a resumed run); the rate counts
  /// only what this process does.
  Progress(std::string label, std::uint64_t total, std::uint64_t already = 0);
  void update(std::uint64_t done, const std::string& detail);

 private:
  std::string label_;
  std::uint64_t total_;
  std::uint64_t already_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace hydestoc
