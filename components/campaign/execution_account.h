#pragma once

// A paced campaign's account of each member's own execution time per step
// (docs/real-time.md): one histogram per member, by its label ("dynamics",
// "sensor", "wind", "arbiter", "guidance:<source>", and "clock" for the
// clock's own work), and, where step_timing.csv is written, each step's
// time. Knows no DDS: the clock feeds it the members' batches.

#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "components/campaign/latency_histogram.h"

namespace hydestoc {

class ExecutionAccount {
 public:
  /// A histogram for `label` from now on, empty until its times come (so
  /// that timing.json shows a member none came from, with n 0).
  void expect(const std::string& label);
  /// `label` took `us` for step `step` of episode `episode`.
  void add(const std::string& label, std::uint32_t episode, std::int64_t step, double us);
  /// Keep each step's time too, for step_timing.csv: of steps below
  /// kKeptSteps (far past any episode's timeout; a later one is only in
  /// the histogram, so that no step number can claim unbounded memory).
  void keep_steps() { keep_steps_ = true; }
  static constexpr std::int64_t kKeptSteps = std::int64_t{1} << 20;

  /// The times `label` has given (0: none, or not expected).
  std::uint64_t count(const std::string& label) const;
  /// The labels, in order.
  std::vector<std::string> labels() const;
  /// `label`'s time of step `step` of `episode`, if it came (keep_steps).
  std::optional<double> at(const std::string& label, std::uint32_t episode,
                           std::int64_t step) const;

  /// "execution p99.9 <label> N us, max <label> N us": the worst of every
  /// label's, for the clock's one line.
  std::string text() const;
  /// {label: LatencyHistogram::json(), ...}.
  nlohmann::ordered_json json() const;
  /// Another rig's json() added in; throws nlohmann::json::exception or
  /// std::out_of_range where it is not one.
  void merge(const nlohmann::json& execution);

 private:
  std::map<std::string, LatencyHistogram> histograms_;
  bool keep_steps_ = false;
  /// label -> episode -> microseconds by step (NaN: none came).
  std::map<std::string, std::map<std::uint32_t, std::vector<float>>> steps_;
};

}  // namespace hydestoc
