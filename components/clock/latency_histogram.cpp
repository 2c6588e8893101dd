#include "components/clock/latency_histogram.h"

#include <algorithm>

namespace hydestoc {

void LatencyHistogram::add(double us, std::uint64_t times) {
  const auto bin = static_cast<std::size_t>(std::max(0.0, us) / kBinUs);
  bins_[std::min(bin, bins_.size() - 1)] += times;
  count_ += times;
}

double LatencyHistogram::quantile(double q) const {
  const auto target = static_cast<std::uint64_t>(q * static_cast<double>(count_));
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    seen += bins_[i];
    if (seen > target)
      return static_cast<double>(i + 1) * kBinUs;
  }
  return static_cast<double>(bins_.size()) * kBinUs;
}

}  // namespace hydestoc
