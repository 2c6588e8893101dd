#include "components/campaign/mpi_farm.h"

#include <fmt/format.h>
#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <future>
#include <optional>
#include <stdexcept>
#include <thread>
#include <vector>

namespace hydestoc {
namespace {

constexpr int kTaskTag = 1, kResultTag = 2, kStopTag = 3;

void check(int code, const char* what) {
  if (code != MPI_SUCCESS)
    throw std::runtime_error(fmt::format("{} failed (MPI error {})", what, code));
}

/// The message `status` announces (from MPI_Probe or MPI_Iprobe).
MpiFarm::Message receive(const MPI_Status& status) {
  int bytes = 0;
  check(MPI_Get_count(&status, MPI_BYTE, &bytes), "MPI_Get_count");
  MpiFarm::Message message(static_cast<std::size_t>(bytes), '\0');
  check(MPI_Recv(message.data(), bytes, MPI_BYTE, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE),
        "MPI_Recv");
  return message;
}

void send(const MpiFarm::Message& message, int rank, int tag) {
  check(MPI_Send(message.data(), static_cast<int>(message.size()), MPI_BYTE, rank, tag,
                 MPI_COMM_WORLD),
        "MPI_Send");
}

}  // namespace

MpiFarm::MpiFarm(int* argc, char*** argv) {
  // Run by hand (not by mpirun), the tool stays a plain process: no MPI
  // start-up, one rank.
  if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMIX_RANK"))
    return;
  initialised_ = true;
  int provided = 0;
  // Only the main thread calls MPI; rank 0's own task runs beside it.
  check(MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiFarm::~MpiFarm() {
  if (initialised_)
    MPI_Finalize();
}

void MpiFarm::farm(std::size_t count, const std::function<Message(std::size_t)>& task,
                   const std::function<Message(std::size_t)>& here,
                   const std::function<void(std::size_t, const Message&)>& done) const {
  std::size_t next = 0, finished = 0;
  // The task each other rank is on, while it is on one.
  std::vector<std::optional<std::size_t>> holding(static_cast<std::size_t>(size_));
  std::optional<std::future<Message>> own;
  std::size_t own_index = 0;
  while (finished < count) {
    for (int w = 1; w < size_ && next < count; ++w) {
      std::optional<std::size_t>& held = holding[static_cast<std::size_t>(w)];
      if (held)
        continue;
      const std::size_t i = next++;
      send(task(i), w, kTaskTag);
      held = i;
    }
    if (!own && next < count) {
      own_index = next++;
      own = std::async(std::launch::async, [&here, i = own_index] { return here(i); });
    }
    int arrived = 0;
    MPI_Status status;
    check(MPI_Iprobe(MPI_ANY_SOURCE, kResultTag, MPI_COMM_WORLD, &arrived, &status), "MPI_Iprobe");
    if (arrived) {
      const Message answer = receive(status);
      std::optional<std::size_t>& held = holding[static_cast<std::size_t>(status.MPI_SOURCE)];
      const std::size_t i = held.value();
      held.reset();
      done(i, answer);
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

void MpiFarm::serve(const std::function<Message(const Message&)>& answer) const {
  for (;;) {
    MPI_Status status;
    check(MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status), "MPI_Probe");
    const Message task = receive(status);
    if (status.MPI_TAG == kStopTag)
      return;
    send(answer(task), 0, kResultTag);
  }
}

void MpiFarm::stop_workers() const {
  for (int w = 1; w < size_; ++w)
    send({}, w, kStopTag);
}

void MpiFarm::abort(int status) const {
  if (initialised_)
    MPI_Abort(MPI_COMM_WORLD, status);
  std::abort();  // MPI_Abort does not return
}

}  // namespace hydestoc
