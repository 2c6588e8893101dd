#pragma once

// How a paced campaign's steps kept time (docs/real-time.md). Step k of an
// episode is released k*dt/F after the episode's step -1 barrier; its Tick
// going out then is its release, and how late it went out its release
// jitter. Its chain is complete at its barrier (the dynamics' StepDone):
// the time from the planned release is its completion latency, and a step
// complete after its release plus the budget is an overrun. Under the
// `wait` policy the plant waits for a late step, so an overrun changes no
// result, only this account. Each member's own execution time per step is
// in execution() (execution_account.h). Knows no DDS.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "components/campaign/execution_account.h"
#include "components/campaign/latency_histogram.h"

namespace hydestoc {

class StepTiming {
 public:
  using Clock = std::chrono::steady_clock;

  /// `budget`: the time a step's chain may take from its release.
  explicit StepTiming(Clock::duration budget);
  Clock::duration budget() const { return budget_; }

  /// Step `step` of episode `episode` was planned for release at `planned`
  /// and its Tick went out at `sent`.
  void released(std::uint32_t episode, std::int64_t step, Clock::time_point planned,
                Clock::time_point sent);
  /// The step last released completed at `at`; true if it overran.
  bool completed(Clock::time_point at);

  std::uint64_t steps() const { return latency_.count(); }
  std::uint64_t overruns() const { return overruns_; }
  const LatencyHistogram& jitter() const { return jitter_; }
  const LatencyHistogram& latency() const { return latency_; }
  /// The members' and the clock's own execution times.
  ExecutionAccount& execution() { return execution_; }
  const ExecutionAccount& execution() const { return execution_; }

  /// One line for the log and the progress line.
  std::string text() const;
  /// timing.json: the budget, the steps, the overruns, both histograms
  /// and the execution times.
  nlohmann::ordered_json json(double realtime_factor, const std::string& policy) const;
  /// step_timing.csv: a row per step with each execution() label's time
  /// (empty where none came); only the header unless rows are kept.
  std::string rows_csv() const;
  void keep_rows();

  /// Another rig's timing.json added in (a campaign over several rigs);
  /// throws InputError naming `file` if it is not one or has another budget.
  /// One without "execution" (an older clock's) adds no execution times.
  void merge(const nlohmann::json& timing, const std::filesystem::path& file);

 private:
  Clock::duration budget_;
  LatencyHistogram jitter_, latency_;
  ExecutionAccount execution_;
  std::uint64_t overruns_ = 0;
  struct Released {
    std::uint32_t episode = 0;
    std::int64_t step = 0;
    Clock::time_point planned;
    double jitter_us = 0.0;
  };
  std::optional<Released> pending_;
  bool keep_rows_ = false;
  struct Row {
    std::uint32_t episode = 0;
    std::int64_t step = 0;
    double jitter_us = 0.0, latency_us = 0.0;
    bool overrun = false;
  };
  std::vector<Row> rows_;
};

}  // namespace hydestoc
