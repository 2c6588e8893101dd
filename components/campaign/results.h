#pragma once

// Campaign results as files: episodes.csv (one row per episode) and the
// summary (a table for people, summary.json for programs). Both rigs write
// through these functions, so their files can be compared byte for byte.
// Formats: config/FORMATS.md. Numbers are written in the shortest form that
// reads back to the same double.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/base/csv_table.h"
#include "sim/episode_result.h"

namespace hydestoc {

/// The configuration columns of every row, so rows of a sweep tell apart.
struct CampaignColumns {
  std::string rule;
  double h_switch_m = 0.0;
  bool tvc = true;
  std::string wind;
};

struct EpisodeRow {
  std::uint64_t episode = 0;
  std::uint64_t seed = 0;
  std::string scenario;
  EpisodeResult result;
  std::int64_t fallbacks = 0;
  /// What flew it: the configuration at its step 0 (live changes there
  /// included) and the later changes, "STEP:CHANGE;..." (empty: none).
  CampaignColumns flown;
  std::string changes;
};

std::string episodes_csv_header();
std::string episodes_csv_row(const EpisodeRow& row);

/// What a summary counts of one row, in the units and to the bits that
/// episodes.csv writes, so that a summary of rows read back from the files
/// (a merge of campaigns) is the same bytes as the campaign's own.
struct RowFigures {
  Outcome outcome = Outcome::kRigFault;
  FailurePhase phase = FailurePhase::kNone;
  double fitness = 0.0;
  std::int64_t fallbacks = 0;
  double miss_m = 0.0, td_vx_mps = 0.0, td_vy_mps = 0.0, td_tilt_deg = 0.0, max_tilt_deg = 0.0,
         fuel_kg = 0.0, time_s = 0.0;
};
RowFigures row_figures(const EpisodeRow& row);
/// Row `i` of an episodes.csv read back; a field that is not what the file
/// writes is refused naming the file, the episode and the column.
RowFigures row_figures(const CsvTable& csv, std::size_t i);

/// Mean, spread and quantiles of one quantity over the landed episodes.
struct Stat {
  double mean = 0.0, std = 0.0, median = 0.0, p95 = 0.0;
  std::size_t n = 0;
};

/// The Stat of any values (std with n - 1; quantiles interpolated).
Stat stat_of(std::vector<double> values);

struct Summary {
  std::size_t episodes = 0;
  std::array<std::size_t, 6> outcome_counts{};        ///< in kAllOutcomes order
  std::array<std::size_t, 3> failure_phase_counts{};  ///< in kFailurePhases order
  Stat miss_m, td_speed_mps, td_vx_abs_mps, td_tilt_abs_deg, max_tilt_deg, fuel_kg, time_s;
  double mean_fitness = 0.0;
  std::int64_t fallbacks = 0;
};

/// Statistics of the quantities over landed episodes (outcome `landed`);
/// the outcome counts and the mean fitness over all.
Summary summarise(const std::vector<RowFigures>& rows);
Summary summarise(const std::vector<EpisodeRow>& rows);
std::string summary_json(const CampaignColumns& columns, const std::string& scenario,
                         std::uint64_t seed, const Summary& summary);
std::string summary_table(const Summary& summary);

}  // namespace hydestoc
