#include "tuning/ga/ga_farm.h"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace hydestoc {
namespace {

/// An individual as it travels: every bit of its genes (never their text,
/// which would round), and where its trainings go.
struct Task {
  std::uint64_t index = 0;
  int id = 0;
  double weights[13] = {};
  int forms[6] = {};
  int landing_bonus = 0;
  double touchdown_impact = 0.0;
  double actor_lr = 0.0, critic_lr = 0.0, gamma = 0.0;
  int batch = 0;
  char name[64] = {};
  char work[2048] = {};
};

struct Result {
  std::uint64_t index = 0;
  double mean = 0.0, spread = 0.0, main_throttle = 0.0, side_share = 0.0, nozzle_deg = 0.0;
};

/// A Task's or a Result's bytes, and back.
template <class T>
MpiFarm::Message message_of(const T& value) {
  static_assert(std::is_trivially_copyable_v<T>);
  return MpiFarm::Message(reinterpret_cast<const char*>(&value), sizeof value);
}

template <class T>
T value_of(const MpiFarm::Message& message) {
  static_assert(std::is_trivially_copyable_v<T>);
  if (message.size() != sizeof(T))
    throw std::runtime_error(
        fmt::format("an MPI message of {} bytes, expected {}", message.size(), sizeof(T)));
  T value;
  std::memcpy(&value, message.data(), sizeof value);
  return value;
}

Task task_of(std::size_t index, const Individual& ind, const std::filesystem::path& work) {
  Task t;
  t.index = index;
  t.id = ind.id;
  std::copy(ind.rsf.weights.begin(), ind.rsf.weights.end(), t.weights);
  for (std::size_t i = 0; i < ind.rsf.forms.size(); ++i)
    t.forms[i] = static_cast<int>(ind.rsf.forms[i]);
  t.landing_bonus = static_cast<int>(ind.rsf.landing_bonus);
  t.touchdown_impact = ind.rsf.touchdown_impact;
  t.actor_lr = ind.hyper.actor_lr;
  t.critic_lr = ind.hyper.critic_lr;
  t.gamma = ind.hyper.gamma;
  t.batch = ind.hyper.batch;
  const std::string w = work.string();
  if (ind.rsf.name.size() >= sizeof t.name || w.size() >= sizeof t.work)
    throw std::runtime_error(
        fmt::format("individual {}: its name or folder is too long for MPI", ind.id));
  ind.rsf.name.copy(t.name, ind.rsf.name.size());
  w.copy(t.work, w.size());
  return t;
}

Individual individual_of(const Task& t) {
  Individual ind;
  ind.id = t.id;
  ind.rsf.name = t.name;
  std::copy(std::begin(t.weights), std::end(t.weights), ind.rsf.weights.begin());
  for (std::size_t i = 0; i < ind.rsf.forms.size(); ++i)
    ind.rsf.forms[i] = static_cast<TermForm>(t.forms[i]);
  ind.rsf.landing_bonus = static_cast<LandingBonus>(t.landing_bonus);
  ind.rsf.touchdown_impact = t.touchdown_impact;
  ind.hyper = Hyperparameters{t.actor_lr, t.critic_lr, t.gamma, t.batch};
  return ind;
}

Result result_of(std::uint64_t index, const GaEvaluation& e) {
  return Result{
      index, e.mean, e.spread, e.usage.main_throttle, e.usage.side_share, e.usage.nozzle_deg};
}

GaEvaluation evaluation_of(const Result& r) {
  return GaEvaluation{r.mean, r.spread, ActuatorUsage{r.main_throttle, r.side_share, r.nozzle_deg}};
}

}  // namespace

void farm_evaluations(const MpiFarm& mpi, const GaJob& job, const std::filesystem::path& work,
                      const std::vector<const Individual*>& todo,
                      const std::function<void(std::size_t, const GaEvaluation&)>& done) {
  // Rank 0's own evaluations travel as the others' do: a Result holds every
  // bit of an evaluation.
  mpi.farm(
      todo.size(), [&](std::size_t i) { return message_of(task_of(i, *todo[i], work)); },
      [&](std::size_t i) {
        return message_of(result_of(i, evaluate_individual(job, work, *todo[i])));
      },
      [&](std::size_t i, const MpiFarm::Message& answer) {
        done(i, evaluation_of(value_of<Result>(answer)));
      });
}

void serve_evaluations(const MpiFarm& mpi, const GaJob& job) {
  spdlog::info("rank {} of {}: serving evaluations", mpi.rank(), mpi.size());
  mpi.serve([&](const MpiFarm::Message& task) {
    const Task t = value_of<Task>(task);
    const Individual ind = individual_of(t);
    const Result r = result_of(t.index, evaluate_individual(job, t.work, ind));
    spdlog::info("rank {}: individual {} done", mpi.rank(), ind.id);
    return message_of(r);
  });
}

}  // namespace hydestoc
