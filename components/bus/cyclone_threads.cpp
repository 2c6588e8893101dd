#include "components/bus/cyclone_threads.h"

#include <fmt/format.h>
#include <sched.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdlib>

#include "components/bus/dds.h"

namespace hydestoc::bus {

std::vector<CycloneThread> cyclone_threads(int priority) {
  const int lowest = sched_get_priority_min(SCHED_FIFO);
  const int highest = sched_get_priority_max(SCHED_FIFO);
  auto at = [&](int offset) { return std::clamp(priority + offset, lowest, highest); };
  // recv above the step's own work: a datagram left in the socket while a
  // step computes may be dropped when the buffer fills, and a lost sample
  // costs a heartbeat and NACK round. The timed events (heartbeats,
  // retransmits) and user-data delivery are on the step's path: at the
  // process's priority. Discovery's delivery and the entity garbage
  // collector are not: below it, above every normal process.
  return {{"recv", at(+1)},
          {"tev", at(0)},
          {"dq.user", at(0)},
          {"dq.builtins", at(-1)},
          {"gc", at(-2)}};
}

void configure_cyclone_threads(int priority) {
  ensure_loopback_config();
  // Cyclone splits CYCLONEDDS_URI at commas and reads the parts in turn:
  // a setting of a later part wins, but of two Thread elements of one name
  // the first does, so a Thread the user's configuration names keeps its
  // settings. An inline part may leave out CycloneDDS and Domain. It has no
  // comma of its own.
  // One receive thread: Cyclone 0.10's Threads section cannot name the
  // second, recvUC (a configuration that does makes no participant).
  std::string fragment =
      "<Internal><MultipleReceiveThreads>false</MultipleReceiveThreads></Internal><Threads>";
  std::string listed;
  for (const CycloneThread& t : cyclone_threads(priority)) {
    fragment += fmt::format(
        "<Thread Name=\"{}\"><Scheduling><Class>realtime</Class><Priority>{}</Priority>"
        "</Scheduling></Thread>",
        t.name, t.priority);
    listed += fmt::format(" {} {}", t.name, t.priority);
  }
  fragment += "</Threads>";
  const std::string uri = fmt::format("{},{}", std::getenv("CYCLONEDDS_URI"), fragment);
  setenv("CYCLONEDDS_URI", uri.c_str(), /*overwrite=*/1);
  spdlog::info("Cyclone's threads, SCHED_FIFO:{}", listed);
}

}  // namespace hydestoc::bus
