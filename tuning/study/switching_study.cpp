#include "tuning/study/switching_study.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "sim/base/gnuplot.h"
#include "sim/base/input_error.h"
#include "sim/base/staged_dir.h"

namespace hydestoc {
namespace {

constexpr double kSignificance = 0.05;

void validate(const SwitchingStudyOptions& o) {
  if (o.h_switch_m.empty())
    throw InputError("--h-switch-m: expected a list of heights in metres, got none");
  for (std::size_t i = 0; i < o.h_switch_m.size(); ++i) {
    const double h = o.h_switch_m[i];
    if (!(h >= 0.0) || !std::isfinite(h))
      throw InputError(fmt::format("--h-switch-m: expected heights >= 0 in metres, got {}", h));
    if (std::find(o.h_switch_m.begin(), o.h_switch_m.begin() + i, h) != o.h_switch_m.begin() + i)
      throw InputError(fmt::format("--h-switch-m: {} is given twice", h));
  }
  if (o.tvc.empty())
    throw InputError("--tvc: expected on, off or on,off, got none");
  for (const std::string& t : o.tvc) {
    if (t != "on" && t != "off")
      throw InputError(fmt::format("--tvc: expected on or off, got '{}'", t));
  }
}

SwitchingAnalysis analyse(const std::string& tvc,
                          const std::vector<const SwitchingGroup*>& groups) {
  SwitchingAnalysis a;
  a.tvc = tvc;
  std::vector<std::vector<double>> samples;
  for (const SwitchingGroup* g : groups) {
    if (g->miss_m.size() >= 2)
      samples.push_back(g->miss_m);
  }
  if (samples.size() >= 2) {
    a.anova = one_way_anova(samples);
    a.equal_variance = brown_forsythe(samples);
  }
  // The optimum: the most landings on the pad, then the smallest mean miss.
  for (std::size_t i = 1; i < groups.size(); ++i) {
    const Summary& s = groups[i]->summary;
    const Summary& b = groups[a.best]->summary;
    if (s.outcome_counts[0] > b.outcome_counts[0] ||
        (s.outcome_counts[0] == b.outcome_counts[0] && s.miss_m.mean < b.miss_m.mean))
      a.best = i;
  }
  const SwitchingGroup& best = *groups[a.best];
  a.best_h_switch_m = best.h_switch_m;
  a.reason = fmt::format(
      "the most landings on the pad ({} of {}) and, among those, the smallest mean miss ({:.3f} m)",
      best.summary.outcome_counts[0], best.summary.episodes, best.summary.miss_m.mean);
  if (a.anova) {
    a.reason += a.anova->p_value < kSignificance
                    ? fmt::format("; the miss differs across h_switch (ANOVA p = {:.3g} < {})",
                                  a.anova->p_value, kSignificance)
                    : fmt::format(
                          "; but the miss does not differ significantly across h_switch "
                          "(ANOVA p = {:.3g} >= {})",
                          a.anova->p_value, kSignificance);
  }
  return a;
}

std::string study_csv(const SwitchingStudy& study) {
  std::string csv =
      "tvc,h_switch_m,episodes,landed,landed_off_pad,failed,mean_miss_m,std_miss_m,"
      "mean_td_speed_mps,mean_fuel_kg,mean_fitness,normality_k2,normality_p\n";
  for (const SwitchingGroup& g : study.groups) {
    const Summary& s = g.summary;
    csv += fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{}\n", g.tvc, g.h_switch_m, s.episodes,
                       s.outcome_counts[0], s.outcome_counts[1],
                       s.episodes - s.outcome_counts[0] - s.outcome_counts[1], s.miss_m.mean,
                       s.miss_m.std, s.td_speed_mps.mean, s.fuel_kg.mean, s.mean_fitness,
                       g.normality ? fmt::format("{}", g.normality->statistic) : "",
                       g.normality ? fmt::format("{}", g.normality->p_value) : "");
  }
  return csv;
}

std::string plot_script(const std::vector<std::string>& tvc) {
  std::string plots;
  for (std::size_t i = 0; i < tvc.size(); ++i) {
    plots += fmt::format(
        "{}\"study.csv\" skip 1 using (strcol(1) eq \"{}\" ? $2 : 1/0):7:8 with yerrorlines lw 2 "
        "title \"TVC {} (mean +- std)\"",
        i == 0 ? "" : ", \\\n     ", tvc[i], tvc[i]);
  }
  return fmt::format(
      R"gp(# Miss distance against the switching altitude (re-render: gnuplot miss_by_h_switch.gp).
set terminal pngcairo size 900,560 font "sans,10"
set output "miss_by_h_switch.png"
set datafile separator ","
set termoption noenhanced
set offsets 0.5, 0.5, 0, 0
set title "HYDESTOC: miss distance by switching altitude"
set xlabel "h_switch (m)"
set ylabel "miss distance at rest (m)"
set key top left
set grid
plot {}
)gp",
      plots);
}

}  // namespace

SwitchingStudy run_switching_study(const SwitchingStudyOptions& o) {
  validate(o);
  StagedDir out(o.campaign.out, o.campaign.replace);
  SwitchingStudy study;
  for (const std::string& tvc : o.tvc) {
    for (double h : o.h_switch_m) {
      CampaignOptions c = o.campaign;
      c.rule = "hydestoc";
      c.tvc = tvc;
      c.h_switch_m = h;
      c.replace = false;
      c.out = out.path() / fmt::format("tvc-{}", tvc) / fmt::format("h-{}", h);
      std::filesystem::create_directories(c.out.parent_path());
      spdlog::info("switching study: TVC {}, h_switch {} m", tvc, h);
      CampaignOutcome run = run_local_campaign(c);
      SwitchingGroup g{tvc, h, run.summary, {}, std::nullopt};
      for (const EpisodeRow& row : run.rows) {
        if (row.result.outcome == Outcome::kLanded || row.result.outcome == Outcome::kLandedOffPad)
          g.miss_m.push_back(row.result.miss_m);
      }
      if (g.miss_m.size() >= 20)
        g.normality = dagostino_pearson(g.miss_m);
      study.groups.push_back(std::move(g));
    }
  }
  for (const std::string& tvc : o.tvc) {
    std::vector<const SwitchingGroup*> groups;
    for (const SwitchingGroup& g : study.groups) {
      if (g.tvc == tvc)
        groups.push_back(&g);
    }
    study.analyses.push_back(analyse(tvc, groups));
  }
  write_file_atomically(out.path() / "study.csv", study_csv(study));
  write_file_atomically(out.path() / "study.txt", switching_study_text(study));
  render_gnuplot(out.path() / "miss_by_h_switch.gp", plot_script(o.tvc));
  out.commit();
  return study;
}

std::string switching_study_text(const SwitchingStudy& study) {
  std::string text;
  for (const SwitchingAnalysis& a : study.analyses) {
    text +=
        fmt::format("TVC {}:\n  {:>8} {:>7} {:>8} {:>7} {:>10} {:>9} {:>11} {:>9} {:>8} {:>14}\n",
                    a.tvc, "h_switch", "landed", "off pad", "failed", "miss [m]", "std [m]",
                    "|td_vy| m/s", "fuel kg", "fitness", "normality p");
    std::size_t index = 0;
    for (const SwitchingGroup& g : study.groups) {
      if (g.tvc != a.tvc)
        continue;
      const Summary& s = g.summary;
      text += fmt::format(
          "  {:>8} {:>7} {:>8} {:>7} {:>10.3f} {:>9.3f} {:>11.3f} {:>9.3f} {:>8.3f} {:>14}{}\n",
          g.h_switch_m, s.outcome_counts[0], s.outcome_counts[1],
          s.episodes - s.outcome_counts[0] - s.outcome_counts[1], s.miss_m.mean, s.miss_m.std,
          s.td_speed_mps.mean, s.fuel_kg.mean, s.mean_fitness,
          g.normality ? fmt::format("{:.3g}", g.normality->p_value) : "n < 20",
          index == a.best ? "  <- optimum" : "");
      ++index;
    }
    if (a.anova) {
      text += fmt::format(
          "  one-way ANOVA of the miss across h_switch: F({:.0f}, {:.0f}) = {:.3f}, p = {:.3g}\n",
          a.anova->df1, a.anova->df2, a.anova->statistic, a.anova->p_value);
      text += fmt::format(
          "  Brown-Forsythe equal variances: F({:.0f}, {:.0f}) = {:.3f}, p = {:.3g}{}\n",
          a.equal_variance->df1, a.equal_variance->df2, a.equal_variance->statistic,
          a.equal_variance->p_value,
          a.equal_variance->p_value < kSignificance
              ? " (variances differ: read the ANOVA with care)"
              : "");
    } else {
      text += "  ANOVA: fewer than two h_switch values with at least two episodes at rest\n";
    }
    text += fmt::format("  optimum: h_switch {} m, for {}\n\n", a.best_h_switch_m, a.reason);
  }
  return text;
}

}  // namespace hydestoc
