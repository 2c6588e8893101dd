#include "tuning/ga/crossval.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>

#include "components/ddpg/policy.h"
#include "components/ddpg/reward_shaping.h"
#include "sim/base/gnuplot.h"
#include "sim/base/input_error.h"
#include "sim/base/plain_name.h"
#include "sim/base/staged_dir.h"
#include "tuning/training/action_repeat.h"
#include "tuning/training/landing_env.h"

namespace hydestoc {
namespace {

std::string heatmap_script(const CrossvalResult& r) {
  std::string xtics, ytics;
  for (std::size_t j = 0; j < r.rsfs.size(); ++j)
    xtics += fmt::format("{}'{}' {}", j ? ", " : "", r.rsfs[j], j);
  for (std::size_t i = 0; i < r.agents.size(); ++i)
    ytics += fmt::format("{}'{}' {}", i ? ", " : "", r.agents[i], i);
  return fmt::format(R"gp(# Cross-validation heat map (re-render: gnuplot crossval_heatmap.gp).
set terminal pngcairo size 900,600 font "sans,10"
set termoption noenhanced
set output "crossval_heatmap.png"
set title "mean return of each agent's test landings under each RSF (z-score per column)"
set xlabel "RSF scoring the landings"
set ylabel "agent (trained policy)"
set xtics ({}) rotate by 20 right
set ytics ({})
set cblabel "z-score in the column"
set palette defined (-2 "#2166ac", 0 "#f7f7f7", 2 "#b2182b")
plot "crossval_z.dat" matrix with image notitle, \
     "crossval_values.dat" using 1:2:3 with labels notitle
)gp",
                     xtics, ytics);
}

/// z[i][j]: agent i's mean return in column j against the other agents.
std::vector<std::vector<double>> column_z(const CrossvalResult& r) {
  std::vector<std::vector<double>> z(r.agents.size(), std::vector<double>(r.rsfs.size(), 0.0));
  for (std::size_t j = 0; j < r.rsfs.size(); ++j) {
    double mean = 0.0, var = 0.0;
    for (const auto& row : r.mean_return)
      mean += row[j] / double(r.agents.size());
    for (const auto& row : r.mean_return)
      var += (row[j] - mean) * (row[j] - mean) / double(r.agents.size());
    for (std::size_t i = 0; i < r.agents.size(); ++i)
      z[i][j] = var > 0.0 ? (r.mean_return[i][j] - mean) / std::sqrt(var) : 0.0;
  }
  return z;
}

}  // namespace

std::uint64_t crossval_landing_seed(std::uint64_t seed) {
  constexpr std::uint64_t kCrossvalSeedSalt = 0xc055fa1ULL;
  return mix_seed(seed, kCrossvalSeedSalt);
}

CrossvalResult run_crossval(const RigSetup& setup, const CrossvalOptions& o) {
  if (o.policies.empty())
    throw InputError("--policies: expected at least one policy file");
  if (o.rsfs.empty())
    throw InputError("--rsf: expected at least one reward-shaping file");
  if (o.landings < 1)
    throw InputError(fmt::format("--landings: expected at least 1, got {}", o.landings));
  std::vector<Policy> policies;
  std::vector<RewardShaping> rsfs;
  CrossvalResult r;
  for (const auto& p : o.policies) {
    policies.push_back(load_policy(p));
    // A trainer's run folder names its policy.json better than the file does.
    r.agents.push_back(p.stem() == "policy" && p.has_parent_path()
                           ? p.parent_path().filename().string()
                           : p.stem().string());
    check_plain_name(r.agents.back(), fmt::format("--policies: {}: the agent's name", p.string()));
  }
  for (const auto& f : o.rsfs) {
    rsfs.push_back(load_reward_shaping(f));
    r.rsfs.push_back(f.stem().string());
    check_plain_name(r.rsfs.back(), fmt::format("--rsf: {}: the file's name", f.string()));
  }
  r.mean_return.assign(policies.size(), std::vector<double>(rsfs.size(), 0.0));
  r.fitness.assign(policies.size(), 0.0);
  r.landed.assign(policies.size(), 0);
  r.precision_error.assign(policies.size(), 0.0);
  for (std::size_t i = 0; i < policies.size(); ++i) {
    for (std::size_t j = 0; j < rsfs.size(); ++j) {
      // Each policy flies as it was trained: its hold and its engine pulses.
      LandingEnv control_env(setup, rsfs[j], o.tvc, policies[i].engine_pulses);
      ActionRepeat env(control_env, policies[i].schedule());
      double fitness = 0.0, precision_error = 0.0;
      int landed = 0;
      for (int e = 0; e < o.landings; ++e) {
        Eigen::VectorXf f = env.reset(crossval_landing_seed(o.seed), std::uint64_t(e));
        double ret = 0.0;
        for (;;) {
          const EnvStep step = env.step(policies[i].act(f));
          ret += step.reward;
          if (step.done)
            break;
          f = step.features;
        }
        r.mean_return[i][j] += ret / o.landings;
        fitness += env.score().fitness / o.landings;
        landed += env.score().success ? 1 : 0;
        precision_error += env.score().precision_error / o.landings;
      }
      r.fitness[i] = fitness;  // the same flights under every RSF
      r.landed[i] = landed;
      r.precision_error[i] = precision_error;
      spdlog::info("crossval: agent {} under RSF {}: mean return {:.2f}", r.agents[i], r.rsfs[j],
                   r.mean_return[i][j]);
    }
    if (r.fitness[i] > r.fitness[r.best_agent])
      r.best_agent = i;
  }
  const auto z = column_z(r);
  for (std::size_t i = 0; i < policies.size(); ++i) {
    std::size_t best = 0;
    for (std::size_t j = 1; j < rsfs.size(); ++j) {
      if (z[i][j] > z[i][best])
        best = j;
    }
    r.best_rsf.push_back(best);
  }
  return r;
}

std::string crossval_text(const CrossvalResult& r) {
  std::string t = fmt::format("{:<28}", "agent \\ RSF (mean return)");
  for (const auto& name : r.rsfs)
    t += fmt::format(" {:>18}", name);
  t += fmt::format(" {:>9} {:>7} {:>13}\n", "fitness", "landed", "miss+|td_vy|");
  for (std::size_t i = 0; i < r.agents.size(); ++i) {
    t += fmt::format("{:<28}", r.agents[i]);
    for (double v : r.mean_return[i])
      t += fmt::format(" {:>18.3f}", v);
    t +=
        fmt::format(" {:>9.3f} {:>7} {:>13.3f}\n", r.fitness[i], r.landed[i], r.precision_error[i]);
  }
  t += fmt::format("best agent: {} (mean fitness {:.3f})\n", r.agents[r.best_agent],
                   r.fitness[r.best_agent]);
  // The RSFs' returns have other scales, so a raw maximum would pick the
  // most generous RSF for every agent.
  t += "best RSF per agent: the column where the agent's z-score (its return standardised over "
       "every agent's returns under that RSF) is highest\n";
  for (std::size_t i = 0; i < r.agents.size(); ++i)
    t += fmt::format("best RSF for {}: {}\n", r.agents[i], r.rsfs[r.best_rsf[i]]);
  return t;
}

void write_crossval(const CrossvalResult& r, const std::filesystem::path& dir, bool replace) {
  StagedDir out(dir, replace);
  std::string csv = "agent,rsf,mean_return,agent_mean_fitness,agent_landed,agent_precision_error\n";
  std::string values, zdat;
  const auto z = column_z(r);
  for (std::size_t i = 0; i < r.agents.size(); ++i) {
    for (std::size_t j = 0; j < r.rsfs.size(); ++j) {
      csv += fmt::format("{},{},{},{},{},{}\n", r.agents[i], r.rsfs[j], r.mean_return[i][j],
                         r.fitness[i], r.landed[i], r.precision_error[i]);
      values += fmt::format("{} {} \"{:.1f}\"\n", j, i, r.mean_return[i][j]);
      zdat += fmt::format("{}{}", j ? " " : "", z[i][j]);
    }
    zdat += "\n";
  }
  write_file_atomically(out.path() / "crossval.csv", csv);
  write_file_atomically(out.path() / "crossval.txt", crossval_text(r));
  write_file_atomically(out.path() / "crossval_values.dat", values);
  write_file_atomically(out.path() / "crossval_z.dat", zdat);
  render_gnuplot(out.path() / "crossval_heatmap.gp", heatmap_script(r));
  out.commit();
}

}  // namespace hydestoc
