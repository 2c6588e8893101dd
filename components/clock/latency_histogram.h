#pragma once

// The clock's step latencies (barrier to barrier), for its rate report.

#include <cstdint>
#include <vector>

namespace hydestoc {

/// Step latencies in 10 us bins up to 100 ms (the last bin takes the rest),
/// so that a campaign of any length needs the same memory.
class LatencyHistogram {
 public:
  /// `times` steps of `us` each.
  void add(double us, std::uint64_t times = 1);
  std::uint64_t count() const { return count_; }
  /// The upper edge of the bin holding quantile q, in microseconds.
  double quantile(double q) const;

 private:
  static constexpr double kBinUs = 10.0;
  std::vector<std::uint64_t> bins_ = std::vector<std::uint64_t>(10000, 0);
  std::uint64_t count_ = 0;
};

}  // namespace hydestoc
