#include "components/campaign/execution_account.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace hydestoc {

void ExecutionAccount::expect(const std::string& label) {
  histograms_[label];
}

void ExecutionAccount::add(const std::string& label, std::uint32_t episode, std::int64_t step,
                           double us) {
  histograms_[label].add(us);
  if (!keep_steps_ || step < 0 || step >= kKeptSteps)
    return;
  std::vector<float>& times = steps_[label][episode];
  const auto index = static_cast<std::size_t>(step);
  if (times.size() <= index)
    times.resize(index + 1, std::numeric_limits<float>::quiet_NaN());
  times[index] = static_cast<float>(us);
}

std::uint64_t ExecutionAccount::count(const std::string& label) const {
  const auto h = histograms_.find(label);
  return h == histograms_.end() ? 0 : h->second.count();
}

std::vector<std::string> ExecutionAccount::labels() const {
  std::vector<std::string> out;
  for (const auto& [label, h] : histograms_)
    out.push_back(label);
  return out;
}

std::optional<double> ExecutionAccount::at(const std::string& label, std::uint32_t episode,
                                           std::int64_t step) const {
  const auto of_label = steps_.find(label);
  if (of_label == steps_.end() || step < 0)
    return std::nullopt;
  const auto times = of_label->second.find(episode);
  const auto index = static_cast<std::size_t>(step);
  if (times == of_label->second.end() || index >= times->second.size() ||
      std::isnan(times->second[index]))
    return std::nullopt;
  return times->second[index];
}

std::string ExecutionAccount::text() const {
  const std::pair<std::string, const LatencyHistogram*> none{"", nullptr};
  auto worst_p999 = none, worst_max = none;
  for (const auto& [label, h] : histograms_) {
    if (h.count() == 0)
      continue;
    if (!worst_p999.second || h.quantile(0.999) > worst_p999.second->quantile(0.999))
      worst_p999 = {label, &h};
    if (!worst_max.second || h.max() > worst_max.second->max())
      worst_max = {label, &h};
  }
  if (!worst_p999.second)
    return "no execution times";
  return fmt::format("execution p99.9 {} {:.0f} us, max {} {:.0f} us", worst_p999.first,
                     worst_p999.second->quantile(0.999), worst_max.first, worst_max.second->max());
}

nlohmann::ordered_json ExecutionAccount::json() const {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  for (const auto& [label, h] : histograms_)
    out[label] = h.json();
  return out;
}

void ExecutionAccount::merge(const nlohmann::json& execution) {
  if (!execution.is_object())
    throw std::out_of_range("'execution' is not an object of histograms");
  for (const auto& [label, h] : execution.items())
    histograms_[label].merge(LatencyHistogram::from_json(h));
}

}  // namespace hydestoc
