#pragma once

// The switching-altitude study (method.md §4): HYDESTOC campaigns over a
// list of h_switch values, for each TVC setting, on the same seeds; per
// configuration the outcome table, a one-way ANOVA of the miss distance
// across the h_switch values, a normality check per group
// (D'Agostino-Pearson) and an equal-variance check (Brown-Forsythe), and
// the optimum named with its reason.

#include <optional>
#include <string>
#include <vector>

#include "components/campaign/campaign.h"
#include "tuning/study/statistics.h"

namespace hydestoc {

struct SwitchingStudyOptions {
  CampaignOptions campaign;  ///< its out is the study's folder
  std::vector<double> h_switch_m;
  std::vector<std::string> tvc;  ///< "on", "off"
};

struct SwitchingGroup {
  std::string tvc;
  double h_switch_m = 0.0;
  Summary summary;
  std::vector<double> miss_m;           ///< of every episode that came to rest
  std::optional<TestResult> normality;  ///< none below 20 values
};

struct SwitchingAnalysis {
  std::string tvc;
  std::optional<TestResult> anova, equal_variance;  ///< none with under two usable groups
  std::size_t best = 0;                             ///< index into the groups of this tvc
  double best_h_switch_m = 0.0;
  std::string reason;
};

struct SwitchingStudy {
  std::vector<SwitchingGroup> groups;  ///< tvc-major, h_switch in the order given
  std::vector<SwitchingAnalysis> analyses;
};

/// Refuses an empty or negative h_switch list, a repeated value, or a TVC
/// setting other than on/off; writes DIR/tvc-T/h-H/ campaign folders,
/// DIR/study.csv, DIR/study.txt and DIR/miss_by_h_switch.png.
SwitchingStudy run_switching_study(const SwitchingStudyOptions& options);

/// The tables and tests as text (what study.txt holds).
std::string switching_study_text(const SwitchingStudy& study);

}  // namespace hydestoc
