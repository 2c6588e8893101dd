#include "tuning/ga/mpi_farm.h"

#include <fmt/format.h>
#include <mpi.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <future>
#include <optional>
#include <stdexcept>
#include <thread>

namespace hydestoc {
namespace {

constexpr int kTaskTag = 1, kResultTag = 2, kStopTag = 3;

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

void check(int code, const char* what) {
  if (code != MPI_SUCCESS)
    throw std::runtime_error(fmt::format("{} failed (MPI error {})", what, code));
}

}  // namespace

MpiFarm::MpiFarm(int* argc, char*** argv) {
  // Run by hand (not by mpirun), the tool stays a plain process: no MPI
  // start-up, one rank.
  if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMIX_RANK"))
    return;
  initialised_ = true;
  int provided = 0;
  // Only the main thread calls MPI; rank 0's own evaluation runs beside it.
  check(MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiFarm::~MpiFarm() {
  if (initialised_)
    MPI_Finalize();
}

void MpiFarm::evaluate(const GaJob& job, const std::filesystem::path& work,
                       const std::vector<const Individual*>& todo,
                       const std::function<void(std::size_t, const GaEvaluation&)>& done) const {
  std::size_t next = 0, finished = 0;
  std::vector<bool> busy(static_cast<std::size_t>(size_), false);
  std::optional<std::future<GaEvaluation>> own;
  std::size_t own_index = 0;
  while (finished < todo.size()) {
    for (int w = 1; w < size_ && next < todo.size(); ++w) {
      if (busy[static_cast<std::size_t>(w)])
        continue;
      const std::size_t i = next++;
      const Task t = task_of(i, *todo[i], work);
      check(MPI_Send(&t, sizeof t, MPI_BYTE, w, kTaskTag, MPI_COMM_WORLD), "MPI_Send");
      busy[static_cast<std::size_t>(w)] = true;
    }
    if (!own && next < todo.size()) {
      own_index = next++;
      own = std::async(std::launch::async, [&job, &work, ind = todo[own_index]] {
        return evaluate_individual(job, work, *ind);
      });
    }
    int arrived = 0;
    MPI_Status status;
    check(MPI_Iprobe(MPI_ANY_SOURCE, kResultTag, MPI_COMM_WORLD, &arrived, &status), "MPI_Iprobe");
    if (arrived) {
      Result r;
      check(MPI_Recv(&r, sizeof r, MPI_BYTE, status.MPI_SOURCE, kResultTag, MPI_COMM_WORLD,
                     MPI_STATUS_IGNORE),
            "MPI_Recv");
      busy[static_cast<std::size_t>(status.MPI_SOURCE)] = false;
      done(static_cast<std::size_t>(r.index), evaluation_of(r));
      ++finished;
      continue;
    }
    if (own && own->wait_for(std::chrono::milliseconds(20)) == std::future_status::ready) {
      done(own_index, own->get());  // rethrows its failure
      own.reset();
      ++finished;
    } else if (!own) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
}

void MpiFarm::serve(const GaJob& job) const {
  spdlog::info("rank {} of {}: serving evaluations", rank_, size_);
  for (;;) {
    MPI_Status status;
    check(MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status), "MPI_Probe");
    if (status.MPI_TAG == kStopTag) {
      check(MPI_Recv(nullptr, 0, MPI_BYTE, 0, kStopTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
            "MPI_Recv");
      return;
    }
    Task t;
    check(MPI_Recv(&t, sizeof t, MPI_BYTE, 0, kTaskTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
          "MPI_Recv");
    const Individual ind = individual_of(t);
    const Result r = result_of(t.index, evaluate_individual(job, t.work, ind));
    spdlog::info("rank {}: individual {} done", rank_, ind.id);
    check(MPI_Send(&r, sizeof r, MPI_BYTE, 0, kResultTag, MPI_COMM_WORLD), "MPI_Send");
  }
}

void MpiFarm::stop_workers() const {
  for (int w = 1; w < size_; ++w)
    check(MPI_Send(nullptr, 0, MPI_BYTE, w, kStopTag, MPI_COMM_WORLD), "MPI_Send");
}

void MpiFarm::abort(int status) const {
  if (initialised_)
    MPI_Abort(MPI_COMM_WORLD, status);
  std::abort();  // MPI_Abort does not return
}

}  // namespace hydestoc
