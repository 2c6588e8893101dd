#pragma once

// Latencies of the clock's steps in fixed bins: the barrier-to-barrier step
// latency of its rate report, and a paced campaign's release jitter and
// completion latency (step_timing.h).

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

namespace hydestoc {

/// Latencies in 10 us bins up to 100 ms (the last bin takes the rest), so
/// that a campaign of any length needs the same memory, and the largest.
class LatencyHistogram {
 public:
  /// `times` steps of `us` each.
  void add(double us, std::uint64_t times = 1);
  /// Adds `other`'s counts (another rig's, for a campaign over several).
  void merge(const LatencyHistogram& other);
  std::uint64_t count() const { return count_; }
  /// The upper edge of the bin holding quantile q, in microseconds.
  double quantile(double q) const;
  /// The largest latency added, in microseconds (0: none).
  double max() const { return max_us_; }

  /// {"n", "p50_us", "p99_us", "p999_us", "max_us", "bins"}: the bins as
  /// [lower edge in us, count] pairs of the bins not empty, so that a
  /// reader can merge histograms.
  nlohmann::ordered_json json() const;
  /// The histogram json() wrote; throws nlohmann::json::exception on another.
  static LatencyHistogram from_json(const nlohmann::json& j);

 private:
  static constexpr double kBinUs = 10.0;
  std::vector<std::uint64_t> bins_ = std::vector<std::uint64_t>(10000, 0);
  std::uint64_t count_ = 0;
  double max_us_ = 0.0;
};

}  // namespace hydestoc
