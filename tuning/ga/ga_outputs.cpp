#include "tuning/ga/ga_outputs.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>

#include "sim/base/gnuplot.h"
#include "sim/base/staged_dir.h"
#include "tuning/ga/ga_genes.h"

namespace hydestoc {

namespace fs = std::filesystem;
using namespace ga_genes;  // NOLINT: the chromosome's layout, in this file's terms

namespace {

std::string individuals_header() {
  std::string csv = "id,generation,phase,parents";
  for (const char* w : RewardShaping::kWeightNames)
    csv += fmt::format(",w_{}", w);
  for (const char* f : RewardShaping::kFormNames)
    csv += fmt::format(",form_{}", f);
  csv +=
      ",actor_lr,critic_lr,gamma,batch,fitness_mean,fitness_std,main_throttle,side_share,"
      "nozzle_deg,training_seeds\n";
  return csv;
}

std::string individuals_csv(const std::vector<Individual>& all) {
  std::string csv = individuals_header();
  for (const Individual& i : all) {
    csv += fmt::format("{},{},{},{}", i.id, i.generation, i.phase, fmt::join(i.parents, ";"));
    for (double w : i.rsf.weights)
      csv += fmt::format(",{}", w);
    for (TermForm f : i.rsf.forms)
      csv += f == TermForm::kAbs ? ",abs" : ",square";
    const Hyperparameters& h = i.hyper;
    csv += fmt::format(",{},{},{},{},{},{},{},{},{},{}\n", h.actor_lr, h.critic_lr, h.gamma,
                       h.batch, i.fitness_mean, i.fitness_std, i.usage.main_throttle,
                       i.usage.side_share, i.usage.nozzle_deg, fmt::join(i.training_seeds, ";"));
  }
  return csv;
}

/// The study's per-phase table: per way an individual was made (the
/// generation-0 phases, each crossover kind, each mutation or none), how
/// many and their fitness.
std::string phases_csv(const std::vector<Individual>& all) {
  std::map<std::string, std::vector<double>> by;
  for (const Individual& i : all) {
    const std::size_t plus = i.phase.find('+');
    by[i.phase.substr(0, plus)].push_back(i.fitness_mean);
    if (i.generation > 0)
      by["mutation:" + (plus == std::string::npos ? "none" : i.phase.substr(plus + 1))].push_back(
          i.fitness_mean);
  }
  std::string csv = "phase,individuals,fitness_mean,fitness_best\n";
  for (const auto& [phase, f] : by) {
    csv += fmt::format("{},{},{},{}\n", phase, f.size(),
                       std::accumulate(f.begin(), f.end(), 0.0) / double(f.size()),
                       *std::max_element(f.begin(), f.end()));
  }
  return csv;
}

/// The mapping candidates: which state term each has on, whether the action
/// costs are on, and how its agent came to use the actuators.
std::string mapping_csv(const std::vector<Individual>& all) {
  std::string csv = "id,term,action_costs,fitness_mean,main_throttle,side_share,nozzle_deg\n";
  for (const Individual& i : all) {
    if (i.phase != "mapping")
      continue;
    std::string term;
    for (std::size_t w : {1, 2, 4, 5, 6, 7, 8, 9}) {  // the state terms
      if (i.rsf.weights[w] > 0.0)
        term = RewardShaping::kWeightNames[w];
    }
    csv +=
        fmt::format("{},{},{},{},{},{},{}\n", i.id, term, i.rsf.weights[kMain] > 0.0 ? "on" : "off",
                    i.fitness_mean, i.usage.main_throttle, i.usage.side_share, i.usage.nozzle_deg);
  }
  return csv;
}

/// The column gnuplot numbers `name` (from 1) in a CSV header line.
std::size_t column_of(const std::string& header, const std::string& name) {
  std::stringstream fields(header.substr(0, header.find('\n')));
  std::size_t column = 1;
  for (std::string field; std::getline(fields, field, ','); ++column) {
    if (field == name)
      return column;
  }
  throw std::logic_error(fmt::format("individuals.csv has no column {}", name));
}

/// The plot reads individuals.csv's columns by their names in its header,
/// so that a column added to the file leaves the plot as it is.
std::string fitness_plot_script() {
  const std::string header = individuals_header();
  return fmt::format(
      R"gp(# Fitness by generation (re-render: gnuplot fitness_by_generation.gp).
set terminal pngcairo size 900,520 font "sans,10"
set output "fitness_by_generation.png"
set datafile separator ","
set title "PbGA: fitness of every individual by generation"
set xlabel "generation"
set xtics 1
set ylabel "mean potential-based fitness (0..5)"
set yrange [0:5.2]
set grid
set key bottom right
plot "individuals.csv" skip 1 using (${generation} + 0.1 * (rand(0) - 0.5)):{fitness} with points pt 7 ps 0.8 title "individual", \
     "" skip 1 using {generation}:{fitness} smooth unique with lines dt 2 title "generation mean"
)gp",
      fmt::arg("generation", column_of(header, "generation")),
      fmt::arg("fitness", column_of(header, "fitness_mean")));
}

}  // namespace

std::string rsf_yaml(const RewardShaping& r) {
  std::string y = fmt::format(
      "# A reward-shaping individual (config/FORMATS.md).\nname: {}\nweights:\n", r.name);
  for (std::size_t i = 0; i < kWeightCount; ++i)
    y += fmt::format("  {}: {}\n", RewardShaping::kWeightNames[i], r.weights[i]);
  y += "forms:\n";
  for (std::size_t i = 0; i < kFormCount; ++i)
    y += fmt::format("  {}: {}\n", RewardShaping::kFormNames[i],
                     r.forms[i] == TermForm::kAbs ? "abs" : "square");
  if (r.landing_bonus != LandingBonus::kFlat)
    y += fmt::format("landing_bonus: {}\n", landing_bonus_name(r.landing_bonus));
  if (r.touchdown_impact != 0.0)
    y += fmt::format("touchdown_impact: {}\n", r.touchdown_impact);
  return y;
}

void write_ga_outputs(const fs::path& dir, const std::vector<Individual>& all,
                      const std::vector<std::vector<int>>& populations, int best_id) {
  const Individual& best = all[std::size_t(best_id)];
  write_file_atomically(dir / "individuals.csv", individuals_csv(all));
  write_file_atomically(dir / "phases.csv", phases_csv(all));
  write_file_atomically(dir / "mapping.csv", mapping_csv(all));
  write_file_atomically(dir / "best_rsf.yaml", rsf_yaml(best.rsf));
  // The best of each generation's population (elites included), for
  // retraining them side by side on fresh seeds (launch/ga_check.sh).
  fs::create_directories(dir / "generation_best");
  for (std::size_t gen = 0; gen < populations.size(); ++gen) {
    int top = populations[gen].front();
    for (int id : populations[gen]) {
      if (all[std::size_t(id)].fitness_mean > all[std::size_t(top)].fitness_mean)
        top = id;
    }
    write_file_atomically(dir / "generation_best" / fmt::format("generation-{}.yaml", gen),
                          rsf_yaml(all[std::size_t(top)].rsf));
  }
  fs::copy_file(
      dir / "trainings" / fmt::format("individual-{}-training-0", best.id) / "policy.json",
      dir / "best_policy.json", fs::copy_options::overwrite_existing);
  render_gnuplot(dir / "fitness_by_generation.gp", fitness_plot_script());
}

}  // namespace hydestoc
