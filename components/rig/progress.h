#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace hydestoc {

/// Logs progress of long work at most once a second, and at the end:
/// "label: done/total (pct), rate/s, about N s left, <detail>".
class Progress {
 public:
  Progress(std::string label, std::uint64_t total);
  void update(std::uint64_t done, const std::string& detail);

 private:
  std::string label_;
  std::uint64_t total_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace hydestoc
