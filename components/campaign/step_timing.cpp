#include "components/campaign/step_timing.h"

#include <fmt/format.h>

#include <algorithm>

#include "sim/base/input_error.h"

namespace hydestoc {
namespace {

double micros(StepTiming::Clock::duration d) {
  return std::chrono::duration<double, std::micro>(d).count();
}

}  // namespace

StepTiming::StepTiming(Clock::duration budget) : budget_(budget) {}

void StepTiming::released(std::uint32_t episode, std::int64_t step, Clock::time_point planned,
                          Clock::time_point sent) {
  const double jitter_us = micros(sent - planned);
  jitter_.add(jitter_us);
  pending_ = Released{episode, step, planned, jitter_us};
}

bool StepTiming::completed(Clock::time_point at) {
  if (!pending_)
    return false;
  const Clock::duration took = at - pending_->planned;
  latency_.add(micros(took));
  const bool overrun = took > budget_;
  overruns_ += overrun ? 1 : 0;
  if (keep_rows_)
    rows_.push_back(
        {pending_->episode, pending_->step, pending_->jitter_us, micros(took), overrun});
  pending_.reset();
  return overrun;
}

std::string StepTiming::text() const {
  return fmt::format(
      "{} steps paced: release jitter p99.9 {:.0f} us, max {:.0f} us; completion latency p99.9 "
      "{:.0f} us, max {:.0f} us; {} overruns of the {:.0f} us budget; {}",
      steps(), jitter_.quantile(0.999), jitter_.max(), latency_.quantile(0.999), latency_.max(),
      overruns_, micros(budget_), execution_.text());
}

nlohmann::ordered_json StepTiming::json(double realtime_factor, const std::string& policy) const {
  return {{"realtime_factor", realtime_factor},
          {"policy", policy},
          {"budget_us", micros(budget_)},
          {"steps", steps()},
          {"overruns", overruns_},
          {"release_jitter", jitter_.json()},
          {"completion_latency", latency_.json()},
          {"execution", execution_.json()}};
}

void StepTiming::keep_rows() {
  keep_rows_ = true;
  execution_.keep_steps();
}

std::string StepTiming::rows_csv() const {
  const std::vector<std::string> labels = execution_.labels();
  std::string csv = "episode,step,release_jitter_us,completion_latency_us,overrun";
  for (std::string label : labels) {
    std::replace(label.begin(), label.end(), ':', '_');  // guidance:pid: exec_guidance_pid_us
    csv += fmt::format(",exec_{}_us", label);
  }
  csv += "\n";
  for (const Row& r : rows_) {
    csv += fmt::format("{},{},{:.1f},{:.1f},{}", r.episode, r.step, r.jitter_us, r.latency_us,
                       r.overrun ? 1 : 0);
    for (const std::string& label : labels) {
      const std::optional<double> us = execution_.at(label, r.episode, r.step);
      csv += us ? fmt::format(",{:.1f}", *us) : std::string(",");
    }
    csv += "\n";
  }
  return csv;
}

void StepTiming::merge(const nlohmann::json& timing, const std::filesystem::path& file) {
  try {
    if (timing.at("budget_us").get<double>() != micros(budget_)) {
      throw InputError(fmt::format("{}: its budget is {} us, not {} us: not one campaign",
                                   file.string(), timing.at("budget_us").get<double>(),
                                   micros(budget_)));
    }
    jitter_.merge(LatencyHistogram::from_json(timing.at("release_jitter")));
    latency_.merge(LatencyHistogram::from_json(timing.at("completion_latency")));
    overruns_ += timing.at("overruns").get<std::uint64_t>();
    if (timing.contains("execution"))
      execution_.merge(timing.at("execution"));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fmt::format("{}: not a timing.json ({})", file.string(), e.what()));
  } catch (const std::out_of_range& e) {
    throw InputError(fmt::format("{}: not a timing.json ({})", file.string(), e.what()));
  }
}

}  // namespace hydestoc
