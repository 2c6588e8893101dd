#include "tuning/pidfit/pid_fit.h"

#include <ceres/ceres.h>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string_view>
#include <tuple>

#include "sim/base/input_error.h"
#include "sim/base/parallel_for.h"

namespace hydestoc {
namespace {

/// A terminal residual of an episode that did not come to rest on its feet.
constexpr double kFailedResidual = 10.0;

/// One fitted gain: where it lives and its open bounds (lo, hi). The fit
/// works on an unbounded u with gain = mid + half tanh(u), which keeps every
/// gain within its bounds: Ceres' own bounds would cost a line search of
/// whole Jacobians (ensembles of simulations) in every iteration. So every
/// starting gain must lie strictly inside (the integral gains may go
/// negative for that).
struct GainParameter {
  std::string_view name;
  double& (*ref)(PidGains&);
  double lo, hi;
  /// Fitted only when the starting gains have it (an optional key).
  bool (*present)(const PidGains&) = [](const PidGains&) { return true; };
  double mid() const { return 0.5 * (lo + hi); }
  double half() const { return 0.5 * (hi - lo); }
  double gain(double u) const { return mid() + half() * std::tanh(u); }
  double u(double gain) const { return std::atanh((gain - mid()) / half()); }
};

// clang-format off
const std::array<GainParameter, 15> kParameters{{
  {"main_engine.kp",         [](PidGains& g) -> double& { return g.main.kp; }, 1.0, 40.0},
  {"main_engine.ki",         [](PidGains& g) -> double& { return g.main.ki; }, -0.5, 0.5},
  {"main_engine.kd",         [](PidGains& g) -> double& { return g.main.kd; }, 1.0, 40.0},
  {"main_engine.x_coupling", [](PidGains& g) -> double& { return g.main.x_coupling; }, 0.0, 0.5},
  {"main_engine.x_gain",     [](PidGains& g) -> double& { return g.main_x_gain; }, 0.0, 200.0},
  {"main_engine.target_dy",  [](PidGains& g) -> double& { return g.main_target_dy; }, -0.3, 0.0},
  {"side_thrusters.kp",      [](PidGains& g) -> double& { return g.side.kp; }, 0.5, 30.0},
  {"side_thrusters.ki",      [](PidGains& g) -> double& { return g.side.ki; }, -0.5, 0.5},
  {"side_thrusters.kd",      [](PidGains& g) -> double& { return g.side.kd; }, 0.5, 30.0},
  {"side_thrusters.x_coupling", [](PidGains& g) -> double& { return g.side.x_coupling; }, 0.0, 4.0},
  {"nozzle.kp",              [](PidGains& g) -> double& { return g.nozzle.kp; }, 0.0, 1.0},
  {"nozzle.ki",              [](PidGains& g) -> double& { return g.nozzle.ki; }, -0.01, 0.01},
  {"nozzle.kd",              [](PidGains& g) -> double& { return g.nozzle.kd; }, 0.0, 30.0},
  {"nozzle.x_coupling",      [](PidGains& g) -> double& { return g.nozzle.x_coupling; }, 0.0, 2.0},
  {"main_engine.descent_knee", [](PidGains& g) -> double& { return *g.main_descent_knee; }, 0.0, 10.0,
   [](const PidGains& g) { return g.main_descent_knee.has_value(); }},
}};
// clang-format on

constexpr int kResidualsPerEpisode = 7;

std::uint64_t ensemble_size(const PidFitOptions& o) {
  std::uint64_t n = 0;
  for (const EnsemblePart& part : o.ensemble)
    n += part.episodes;
  return n;
}

using Parameters = std::vector<GainParameter>;

/// The gains fitted from `start` (those it has), with the options' bounds
/// in place of the defaults.
Parameters parameters_of(const PidFitOptions& options, const PidGains& start) {
  Parameters p;
  for (GainParameter g : kParameters) {
    if (!g.present(start))
      continue;
    const auto bound = options.bounds.find(std::string(g.name));
    if (bound != options.bounds.end())
      std::tie(g.lo, g.hi) = bound->second;
    p.push_back(g);
  }
  return p;
}

PidGains gains_of(const Parameters& parameters, const PidGains& base, const double* u) {
  PidGains g = base;
  for (std::size_t i = 0; i < parameters.size(); ++i)
    parameters[i].ref(g) = parameters[i].gain(u[i]);
  return g;
}

double finite_or(double v, double fallback) {
  return std::isfinite(v) ? v : fallback;
}

/// The seeds of the ensemble, apart from any campaign's of the same seed.
std::uint64_t ensemble_seed(std::uint64_t seed) {
  return mix_seed(seed, 0x91df17ULL);
}

void episode_residuals(LocalRig& rig, const ResidualScales& k, std::uint64_t seed,
                       std::uint64_t index, double* r) {
  double sum_x2 = 0.0, sum_theta2 = 0.0, n = 0.0;
  const EpisodeRecord rec = rig.run_episode(seed, index, [&](const StepRecord& s) {
    sum_x2 += s.state.x_m * s.state.x_m;
    sum_theta2 += s.state.theta_rad * s.state.theta_rad;
    n += 1.0;
  });
  const EpisodeResult& res = rec.result;
  *r++ = finite_or(std::sqrt(sum_x2 / std::max(n, 1.0)) / k.lateral_rms_m, kFailedResidual);
  *r++ = finite_or(std::sqrt(sum_theta2 / std::max(n, 1.0)) / k.tilt_rms_rad, kFailedResidual);
  const bool rest = res.outcome == Outcome::kLanded || res.outcome == Outcome::kLandedOffPad;
  for (const auto& [value, scale] :
       {std::pair{res.miss_m, k.miss_m}, std::pair{res.td_vx_mps, k.td_vx_mps},
        std::pair{res.td_vy_mps, k.td_vy_mps}, std::pair{res.td_tilt_rad, k.td_tilt_rad},
        std::pair{res.fuel_kg, k.fuel_kg}})
    *r++ = rest ? finite_or(value / scale, kFailedResidual) : kFailedResidual;
}

}  // namespace

std::vector<EnsemblePart> parse_ensemble(const std::string& text, const std::string& what) {
  std::vector<EnsemblePart> parts;
  std::size_t at = 0;
  while (at <= text.size()) {
    const std::size_t comma = std::min(text.find(',', at), text.size());
    const std::string item = text.substr(at, comma - at);
    const std::size_t colon = item.find(':');
    EnsemblePart part;
    std::size_t used = 0;
    try {
      if (colon == std::string::npos || colon == 0)
        throw std::invalid_argument("no set");
      part.scenario = item.substr(0, colon);
      part.episodes = std::stoull(item.substr(colon + 1), &used);
      if (used != item.size() - colon - 1 || part.episodes == 0)
        throw std::invalid_argument("count");
    } catch (const std::exception&) {
      throw InputError(fmt::format(
          "{}: expected SET:EPISODES[,SET:EPISODES...] with EPISODES >= 1, got '{}'", what, text));
    }
    parts.push_back(part);
    at = comma + 1;
  }
  return parts;
}

void set_residual_scale(ResidualScales& scales, const std::string& text, const std::string& what) {
  const std::size_t eq = text.find('=');
  const std::string name = text.substr(0, std::min(eq, text.size()));
  const std::map<std::string, double*> by_name{{"lateral_rms", &scales.lateral_rms_m},
                                               {"tilt_rms", &scales.tilt_rms_rad},
                                               {"miss", &scales.miss_m},
                                               {"td_vx", &scales.td_vx_mps},
                                               {"td_vy", &scales.td_vy_mps},
                                               {"td_tilt", &scales.td_tilt_rad},
                                               {"fuel", &scales.fuel_kg}};
  const auto it = by_name.find(name);
  char* end = nullptr;
  const std::string value = eq == std::string::npos ? "" : text.substr(eq + 1);
  const double v = std::strtod(value.c_str(), &end);
  if (it == by_name.end() || value.empty() || *end != '\0' || !(v > 0.0) || !std::isfinite(v)) {
    throw InputError(fmt::format(
        "{}: expected NAME=VALUE with VALUE > 0 and NAME one of lateral_rms, tilt_rms, miss, "
        "td_vx, td_vy, td_tilt, fuel; got '{}'",
        what, text));
  }
  *it->second = v;
}

void set_gain_bound(PidFitOptions& options, const std::string& text, const std::string& what) {
  const std::size_t eq = text.find('=');
  const std::size_t colon = text.find(':', eq == std::string::npos ? 0 : eq);
  const std::string name = text.substr(0, std::min(eq, text.size()));
  const bool known = std::any_of(kParameters.begin(), kParameters.end(),
                                 [&](const GainParameter& p) { return p.name == name; });
  double lo = 0.0, hi = 0.0;
  bool numbers = eq != std::string::npos && colon != std::string::npos;
  if (numbers) {
    const std::string lo_text = text.substr(eq + 1, colon - eq - 1),
                      hi_text = text.substr(colon + 1);
    char *lo_end = nullptr, *hi_end = nullptr;
    lo = std::strtod(lo_text.c_str(), &lo_end);
    hi = std::strtod(hi_text.c_str(), &hi_end);
    numbers = !lo_text.empty() && !hi_text.empty() && *lo_end == '\0' && *hi_end == '\0';
  }
  if (!known || !numbers || !std::isfinite(lo) || !std::isfinite(hi) || !(lo < hi)) {
    std::string names;
    for (const GainParameter& p : kParameters)
      names += fmt::format("{}{}", names.empty() ? "" : ", ", p.name);
    throw InputError(
        fmt::format("{}: expected GAIN=LO:HI with finite LO < HI and GAIN one of {}; got '{}'",
                    what, names, text));
  }
  options.bounds[name] = {lo, hi};
}

std::vector<double> pid_fit_residuals(const RigSetup& base, const PidFitOptions& options,
                                      const PidGains& gains) {
  // Episode i of the ensemble, flat over the parts.
  std::vector<std::pair<const EnsemblePart*, std::uint64_t>> episodes;
  for (const EnsemblePart& part : options.ensemble) {
    for (std::uint64_t e = 0; e < part.episodes; ++e)
      episodes.emplace_back(&part, e);
  }
  std::vector<double> r(episodes.size() * kResidualsPerEpisode);
  // Each worker has rigs of its own (one per set); each episode's residuals
  // land in its own slots, so any jobs gives the same.
  std::vector<std::map<std::string, LocalRig>> rigs(static_cast<std::size_t>(options.jobs));
  parallel_for(episodes.size(), options.jobs, [&](int worker, std::size_t i) {
    std::map<std::string, LocalRig>& own = rigs[static_cast<std::size_t>(worker)];
    const EnsemblePart& part = *episodes[i].first;
    auto rig = own.find(part.scenario);
    if (rig == own.end()) {
      RigSetup setup = base;
      setup.gains = gains;
      setup.scenario_set = part.scenario;
      rig = own.emplace(part.scenario, LocalRig(setup)).first;
    }
    episode_residuals(rig->second, options.scales, ensemble_seed(options.seed), episodes[i].second,
                      &r[i * kResidualsPerEpisode]);
  });
  return r;
}

namespace {

/// The ensemble's residuals as a Ceres cost, with a forward-difference
/// Jacobian on a fixed step in u (Ceres' own numeric differentiation takes
/// its step relative to the value, which is nothing where u is 0).
class EnsembleCost final : public ceres::CostFunction {
 public:
  EnsembleCost(const RigSetup& base, const PidFitOptions& options)
      : base_(base), options_(options) {
    set_num_residuals(static_cast<int>(ensemble_size(options) * kResidualsPerEpisode));
    mutable_parameter_block_sizes()->push_back(static_cast<int>(parameters_.size()));
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    std::vector<double> x(parameters[0], parameters[0] + parameters_.size());
    const std::vector<double> r = residuals_at(x);
    std::copy(r.begin(), r.end(), residuals);
    if (jacobians == nullptr || jacobians[0] == nullptr)
      return true;
    const std::size_t n = parameters_.size();
    const double h = options_.step;
    for (std::size_t j = 0; j < n; ++j) {
      std::vector<double> xj = x;
      xj[j] += h;
      const std::vector<double> rj = residuals_at(xj);
      for (std::size_t i = 0; i < r.size(); ++i)
        jacobians[0][i * n + j] = (rj[i] - r[i]) / h;  // row-major
    }
    return true;
  }

 private:
  std::vector<double> residuals_at(const std::vector<double>& x) const {
    return pid_fit_residuals(base_, options_, gains_of(parameters_, base_.gains, x.data()));
  }

  const RigSetup& base_;
  const PidFitOptions& options_;
  const Parameters parameters_ = parameters_of(options_, base_.gains);
};

}  // namespace

PidFitResult fit_pid_gains(const RigSetup& base, const PidFitOptions& options) {
  if (ensemble_size(options) == 0)
    throw InputError("--ensemble: expected at least one episode");
  for (const EnsemblePart& part : options.ensemble)
    base.scenarios.set(part.scenario, "--ensemble");  // refuses an unknown name
  const Parameters parameters = parameters_of(options, base.gains);
  for (const auto& [name, bound] : options.bounds) {
    if (std::none_of(parameters.begin(), parameters.end(),
                     [&](const GainParameter& p) { return p.name == name; })) {
      throw InputError(
          fmt::format("--bound: {} is not fitted: the starting gains have no such key", name));
    }
  }
  std::vector<double> x(parameters.size());
  PidGains start = base.gains;
  for (std::size_t i = 0; i < parameters.size(); ++i) {
    const GainParameter& p = parameters[i];
    const double v = p.ref(start);
    if (!(v > p.lo && v < p.hi)) {
      throw InputError(
          fmt::format("{}: the starting gain {} is not strictly inside the fit's bounds ({}, {})",
                      p.name, v, p.lo, p.hi));
    }
    x[i] = p.u(v);
  }

  ceres::Problem problem;
  problem.AddResidualBlock(new EnsembleCost(base, options), nullptr, x.data());
  ceres::Solver::Options solver;
  solver.max_num_iterations = options.max_iterations;
  solver.linear_solver_type = ceres::DENSE_QR;
  // A simulated cost is far from quadratic: start with short, damped steps.
  solver.initial_trust_region_radius = options.initial_radius;
  solver.minimizer_progress_to_stdout = false;
  solver.logging_type = ceres::SILENT;
  struct ProgressLog : ceres::IterationCallback {
    ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
      spdlog::info("pidfit iteration {}: cost {:.6g}, step {}, {:.1f} s", s.iteration, s.cost,
                   s.step_is_successful ? "taken" : "rejected", s.cumulative_time_in_seconds);
      return ceres::SOLVER_CONTINUE;
    }
  } progress;
  solver.callbacks.push_back(&progress);
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);

  PidFitResult out;
  out.gains = gains_of(parameters, base.gains, x.data());
  out.initial_cost = summary.initial_cost;
  out.final_cost = summary.final_cost;
  out.summary = summary.FullReport();
  for (const GainParameter& p : parameters) {
    out.summary += fmt::format("\n{:26} {:>14.8g} -> {:>14.8g}  in ({}, {})", p.name, p.ref(start),
                               p.ref(out.gains), p.lo, p.hi);
  }
  out.summary += "\n";
  return out;
}

}  // namespace hydestoc
