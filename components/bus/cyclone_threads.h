#pragma once

// Cyclone DDS's own threads under --rt (docs/real-time.md): each gets
// SCHED_FIFO at a priority derived from its process's, through the Threads
// section of Cyclone's configuration, rather than by inheritance.

#include <string>
#include <vector>

namespace hydestoc::bus {

struct CycloneThread {
  const char* name;  ///< Cyclone's name for it (Threads/Thread[@Name], the thread's comm)
  int priority;      ///< SCHED_FIFO priority
};

/// The priorities for a process at SCHED_FIFO `priority`, each clamped to
/// the system's SCHED_FIFO range.
std::vector<CycloneThread> cyclone_threads(int priority);

/// Adds to CYCLONEDDS_URI (the loopback configuration where it is unset)
/// an inline configuration that gives cyclone_threads(priority) their
/// priorities and keeps every receive socket on the one receive thread
/// that Cyclone 0.10's Threads section can name. Before the participant.
void configure_cyclone_threads(int priority);

}  // namespace hydestoc::bus
