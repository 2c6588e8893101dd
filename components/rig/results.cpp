#include "components/rig/results.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>

namespace hydestoc {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

/// Linear-interpolated quantile of sorted values (q in [0, 1]).
double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty())
    return 0.0;
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

nlohmann::json stat_json(const Stat& s) {
  return {{"mean", s.mean}, {"std", s.std}, {"median", s.median}, {"p95", s.p95}, {"n", s.n}};
}

struct NamedStat {
  const char* name;
  const char* unit;
  Stat Summary::*member;
  std::function<double(const EpisodeResult&)> value;
};

const std::vector<NamedStat>& named_stats() {
  static const std::vector<NamedStat> stats{
      {"miss_m", "m", &Summary::miss_m, [](const EpisodeResult& r) { return r.miss_m; }},
      {"td_speed_mps", "m/s", &Summary::td_speed_mps,
       [](const EpisodeResult& r) { return std::abs(r.td_vy_mps); }},
      {"td_vx_abs_mps", "m/s", &Summary::td_vx_abs_mps,
       [](const EpisodeResult& r) { return std::abs(r.td_vx_mps); }},
      {"td_tilt_abs_deg", "deg", &Summary::td_tilt_abs_deg,
       [](const EpisodeResult& r) { return std::abs(r.td_tilt_rad) * kDeg; }},
      {"max_tilt_deg", "deg", &Summary::max_tilt_deg,
       [](const EpisodeResult& r) { return r.max_tilt_rad * kDeg; }},
      {"fuel_kg", "kg", &Summary::fuel_kg, [](const EpisodeResult& r) { return r.fuel_kg; }},
      {"time_s", "s", &Summary::time_s, [](const EpisodeResult& r) { return r.time_s; }},
  };
  return stats;
}

}  // namespace

Stat stat_of(std::vector<double> values) {
  Stat s;
  s.n = values.size();
  if (values.empty())
    return s;
  double sum = 0.0;
  for (double v : values)
    sum += v;
  s.mean = sum / static_cast<double>(s.n);
  double sq = 0.0;
  for (double v : values)
    sq += (v - s.mean) * (v - s.mean);
  s.std = s.n > 1 ? std::sqrt(sq / static_cast<double>(s.n - 1)) : 0.0;
  std::sort(values.begin(), values.end());
  s.median = quantile(values, 0.5);
  s.p95 = quantile(values, 0.95);
  return s;
}

std::string episodes_csv_header() {
  return "episode,seed,scenario,controller,h_switch_m,tvc,wind,outcome,miss_m,td_vx,td_vy,"
         "td_tilt_deg,max_tilt_deg,fuel_kg,time_s,fitness,steps,fallbacks,td_time_s,"
         "failure_phase,changes\n";
}

void add_change(std::string& changes, std::int64_t step, const std::string& change) {
  changes += fmt::format("{}{}:{}", changes.empty() ? "" : ";", step, change);
}

std::string episodes_csv_row(const EpisodeRow& row) {
  const EpisodeResult& r = row.result;
  const CampaignColumns& c = row.flown;
  return fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                     row.episode, row.seed, row.scenario, c.controller, c.h_switch_m,
                     c.tvc ? "on" : "off", c.wind, outcome_name(r.outcome), r.miss_m, r.td_vx_mps,
                     r.td_vy_mps, r.td_tilt_rad * kDeg, r.max_tilt_rad * kDeg, r.fuel_kg, r.time_s,
                     r.fitness, r.steps, row.fallbacks,
                     r.touched_down ? fmt::format("{}", r.td_time_s) : "",
                     failure_phase_name(failure_phase(r)), row.changes);
}

Summary summarise(const std::vector<EpisodeRow>& rows) {
  Summary s;
  s.episodes = rows.size();
  double fitness = 0.0;
  for (const EpisodeRow& row : rows) {
    const auto at = std::find(kAllOutcomes.begin(), kAllOutcomes.end(), row.result.outcome);
    ++s.outcome_counts[static_cast<std::size_t>(at - kAllOutcomes.begin())];
    const FailurePhase phase = failure_phase(row.result);
    if (phase != FailurePhase::kNone) {
      const auto p = std::find(kFailurePhases.begin(), kFailurePhases.end(), phase);
      ++s.failure_phase_counts[static_cast<std::size_t>(p - kFailurePhases.begin())];
    }
    fitness += row.result.fitness;
    s.fallbacks += row.fallbacks;
  }
  s.mean_fitness = rows.empty() ? 0.0 : fitness / static_cast<double>(rows.size());
  for (const NamedStat& stat : named_stats()) {
    std::vector<double> values;
    for (const EpisodeRow& row : rows) {
      if (row.result.outcome == Outcome::kLanded)
        values.push_back(stat.value(row.result));
    }
    s.*stat.member = stat_of(std::move(values));
  }
  return s;
}

std::string summary_json(const CampaignColumns& c, const std::string& scenario, std::uint64_t seed,
                         const Summary& s) {
  nlohmann::ordered_json j;
  j["controller"] = c.controller;
  j["scenario"] = scenario;
  j["seed"] = seed;
  j["h_switch_m"] = c.h_switch_m;
  j["tvc"] = c.tvc ? "on" : "off";
  j["wind"] = c.wind;
  j["episodes"] = s.episodes;
  for (std::size_t i = 0; i < kAllOutcomes.size(); ++i) {
    j["outcomes"][std::string(outcome_name(kAllOutcomes[i]))] = s.outcome_counts[i];
  }
  for (const NamedStat& stat : named_stats())
    j["landed"][stat.name] = stat_json(s.*stat.member);
  for (std::size_t i = 0; i < kFailurePhases.size(); ++i) {
    j["failure_phases"][std::string(failure_phase_name(kFailurePhases[i]))] =
        s.failure_phase_counts[i];
  }
  j["mean_fitness"] = s.mean_fitness;
  j["fallbacks"] = s.fallbacks;
  return j.dump(2) + "\n";
}

std::string summary_table(const Summary& s) {
  std::string out = fmt::format("episodes {}:", s.episodes);
  for (std::size_t i = 0; i < kAllOutcomes.size(); ++i) {
    out += fmt::format(" {} {}", outcome_name(kAllOutcomes[i]), s.outcome_counts[i]);
  }
  out += "\nfailed:";
  for (std::size_t i = 0; i < kFailurePhases.size(); ++i)
    out += fmt::format(" {} {}", failure_phase_name(kFailurePhases[i]), s.failure_phase_counts[i]);
  out += fmt::format("\nmean fitness {:.3f} (of 5); guidance fallbacks {}\n", s.mean_fitness,
                     s.fallbacks);
  out += fmt::format("over {} landed episodes:\n", s.miss_m.n);
  out += fmt::format("  {:<16} {:>10} {:>10} {:>10} {:>10}\n", "quantity", "mean", "std", "median",
                     "p95");
  for (const NamedStat& stat : named_stats()) {
    const Stat& v = s.*stat.member;
    out +=
        fmt::format("  {:<16} {:>10.4f} {:>10.4f} {:>10.4f} {:>10.4f}\n",
                    fmt::format("{} [{}]", stat.name, stat.unit), v.mean, v.std, v.median, v.p95);
  }
  return out;
}

}  // namespace hydestoc
