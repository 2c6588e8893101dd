#include "components/campaign/results.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <numbers>
#include <stdexcept>

#include "sim/base/input_error.h"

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
  std::function<double(const RowFigures&)> value;
};

const std::vector<NamedStat>& named_stats() {
  static const std::vector<NamedStat> stats{
      {"miss_m", "m", &Summary::miss_m, [](const RowFigures& r) { return r.miss_m; }},
      {"td_speed_mps", "m/s", &Summary::td_speed_mps,
       [](const RowFigures& r) { return std::abs(r.td_vy_mps); }},
      {"td_vx_abs_mps", "m/s", &Summary::td_vx_abs_mps,
       [](const RowFigures& r) { return std::abs(r.td_vx_mps); }},
      {"td_tilt_abs_deg", "deg", &Summary::td_tilt_abs_deg,
       [](const RowFigures& r) { return std::abs(r.td_tilt_deg); }},
      {"max_tilt_deg", "deg", &Summary::max_tilt_deg,
       [](const RowFigures& r) { return r.max_tilt_deg; }},
      {"fuel_kg", "kg", &Summary::fuel_kg, [](const RowFigures& r) { return r.fuel_kg; }},
      {"time_s", "s", &Summary::time_s, [](const RowFigures& r) { return r.time_s; }},
  };
  return stats;
}

/// The enumerator whose name is `text`; refused naming the field.
template <typename Enum, std::size_t N, typename NameOf>
Enum parse_name(const std::array<Enum, N>& all, NameOf name_of, const std::string& text,
                const std::string& what) {
  for (const Enum e : all) {
    if (name_of(e) == text)
      return e;
  }
  throw InputError(fmt::format("{}: unknown value '{}'", what, text));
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
  return "episode,seed,scenario,rule,h_switch_m,tvc,wind,outcome,miss_m,td_vx,td_vy,"
         "td_tilt_deg,max_tilt_deg,fuel_kg,time_s,fitness,steps,fallbacks,td_time_s,"
         "failure_phase,changes\n";
}

RowFigures row_figures(const EpisodeRow& row) {
  const EpisodeResult& r = row.result;
  return RowFigures{r.outcome,
                    failure_phase(r),
                    r.fitness,
                    row.fallbacks,
                    r.miss_m,
                    r.td_vx_mps,
                    r.td_vy_mps,
                    r.td_tilt_rad * kDeg,
                    r.max_tilt_rad * kDeg,
                    r.fuel_kg,
                    r.time_s};
}

RowFigures row_figures(const CsvTable& csv, std::size_t i) {
  const std::vector<std::string>& row = csv.rows.at(i);
  const std::string where =
      fmt::format("{}, episode {}", csv.file.string(), row[csv.at("episode")]);
  auto number = [&](const char* column) { return csv.number(row[csv.at(column)]); };
  RowFigures f;
  f.outcome = parse_name(kAllOutcomes, outcome_name, row[csv.at("outcome")], where + ", outcome");
  const std::string phase = row[csv.at("failure_phase")];
  f.phase = phase == failure_phase_name(FailurePhase::kNone)
                ? FailurePhase::kNone
                : parse_name(kFailurePhases, failure_phase_name, phase, where + ", failure_phase");
  f.fitness = number("fitness");
  const std::string fallbacks = row[csv.at("fallbacks")];
  try {
    std::size_t used = 0;
    f.fallbacks = std::stoll(fallbacks, &used);
    if (used != fallbacks.size())
      throw std::invalid_argument("trailing text");
  } catch (const std::exception&) {
    throw InputError(
        fmt::format("{}, fallbacks: expected a whole number, got '{}'", where, fallbacks));
  }
  f.miss_m = number("miss_m");
  f.td_vx_mps = number("td_vx");
  f.td_vy_mps = number("td_vy");
  f.td_tilt_deg = number("td_tilt_deg");
  f.max_tilt_deg = number("max_tilt_deg");
  f.fuel_kg = number("fuel_kg");
  f.time_s = number("time_s");
  return f;
}

std::string episodes_csv_row(const EpisodeRow& row) {
  const EpisodeResult& r = row.result;
  const CampaignColumns& c = row.flown;
  const RowFigures f = row_figures(row);
  return fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                     row.episode, row.seed, row.scenario, c.rule, c.h_switch_m,
                     c.tvc ? "on" : "off", c.wind, outcome_name(f.outcome), f.miss_m, f.td_vx_mps,
                     f.td_vy_mps, f.td_tilt_deg, f.max_tilt_deg, f.fuel_kg, f.time_s, f.fitness,
                     r.steps, f.fallbacks, r.touched_down ? fmt::format("{}", r.td_time_s) : "",
                     failure_phase_name(f.phase), row.changes);
}

Summary summarise(const std::vector<RowFigures>& rows) {
  Summary s;
  s.episodes = rows.size();
  double fitness = 0.0;
  for (const RowFigures& row : rows) {
    const auto at = std::find(kAllOutcomes.begin(), kAllOutcomes.end(), row.outcome);
    ++s.outcome_counts[static_cast<std::size_t>(at - kAllOutcomes.begin())];
    if (row.phase != FailurePhase::kNone) {
      const auto p = std::find(kFailurePhases.begin(), kFailurePhases.end(), row.phase);
      ++s.failure_phase_counts[static_cast<std::size_t>(p - kFailurePhases.begin())];
    }
    fitness += row.fitness;
    s.fallbacks += row.fallbacks;
  }
  s.mean_fitness = rows.empty() ? 0.0 : fitness / static_cast<double>(rows.size());
  for (const NamedStat& stat : named_stats()) {
    std::vector<double> values;
    for (const RowFigures& row : rows) {
      if (row.outcome == Outcome::kLanded)
        values.push_back(stat.value(row));
    }
    s.*stat.member = stat_of(std::move(values));
  }
  return s;
}

Summary summarise(const std::vector<EpisodeRow>& rows) {
  std::vector<RowFigures> figures;
  figures.reserve(rows.size());
  for (const EpisodeRow& row : rows)
    figures.push_back(row_figures(row));
  return summarise(figures);
}

std::string summary_json(const CampaignColumns& c, const std::string& scenario, std::uint64_t seed,
                         const Summary& s) {
  nlohmann::ordered_json j;
  j["rule"] = c.rule;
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
