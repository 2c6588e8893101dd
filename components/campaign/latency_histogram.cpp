#include "components/campaign/latency_histogram.h"

#include <algorithm>
#include <stdexcept>

namespace hydestoc {

void LatencyHistogram::add(double us, std::uint64_t times) {
  const auto bin = static_cast<std::size_t>(std::max(0.0, us) / kBinUs);
  bins_[std::min(bin, bins_.size() - 1)] += times;
  count_ += times;
  if (times > 0)
    max_us_ = std::max(max_us_, us);
}

void LatencyHistogram::merge(const LatencyHistogram& other) {
  for (std::size_t i = 0; i < bins_.size(); ++i)
    bins_[i] += other.bins_[i];
  count_ += other.count_;
  max_us_ = std::max(max_us_, other.max_us_);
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

nlohmann::ordered_json LatencyHistogram::json() const {
  nlohmann::ordered_json bins = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    if (bins_[i] > 0)
      bins.push_back({static_cast<double>(i) * kBinUs, bins_[i]});
  }
  return {{"n", count_},
          {"p50_us", quantile(0.5)},
          {"p99_us", quantile(0.99)},
          {"p999_us", quantile(0.999)},
          {"max_us", max_us_},
          {"bins", bins}};
}

LatencyHistogram LatencyHistogram::from_json(const nlohmann::json& j) {
  LatencyHistogram h;
  for (const auto& bin : j.at("bins")) {
    const double edge_us = bin.at(0).get<double>();
    if (!(edge_us >= 0.0) || edge_us / kBinUs >= static_cast<double>(h.bins_.size()))
      throw std::out_of_range("a latency bin outside the histogram's");
    const auto index = static_cast<std::size_t>(edge_us / kBinUs);
    h.bins_[index] += bin.at(1).get<std::uint64_t>();
  }
  h.count_ = j.at("n").get<std::uint64_t>();
  std::uint64_t binned = 0;
  for (std::uint64_t n : h.bins_)
    binned += n;
  if (binned != h.count_)
    throw std::out_of_range("its bins do not add up to its n");
  h.max_us_ = j.at("max_us").get<double>();
  return h;
}

}  // namespace hydestoc
