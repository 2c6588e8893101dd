#pragma once

// The real-time mode of a rig's processes (--rt; docs/real-time.md): the
// process runs under SCHED_FIFO at its role's priority, optionally pinned to
// CPUs, with its memory locked and its stack and heap touched beforehand, so
// that a steady step neither waits for a page nor for a normal process.
// Entered before the DDS participant is made: Cyclone's threads get their
// own SCHED_FIFO priorities from its configuration (cyclone_threads.h), and
// every other thread inherits the process's. Nothing here changes a system
// setting.

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace hydestoc::bus {

struct RealTimeOptions {
  bool enabled = false;
  int priority = 0;       ///< SCHED_FIFO priority
  std::vector<int> cpus;  ///< empty: every CPU the process may use
};

/// Adds --rt, --rt-priority (default `default_priority`) and --rt-cpus.
void add_real_time_options(CLI::App& app, RealTimeOptions& options, int default_priority);

/// Enters the real-time mode if asked; refuses (InputError, exit 2) what
/// the system refuses, naming the call, the reason and the limit.
void enter_real_time(const RealTimeOptions& options);

/// The memory part of the real-time mode alone (enter_real_time does it
/// after SCHED_FIFO): locks every present and future page (mlockall),
/// touches a stack and a heap larger than a step needs and keeps the heap
/// (no trimming, no mmap), so that a steady step takes no page fault.
/// Refuses (InputError, exit 2) what the system refuses, naming the limit.
void lock_memory();

/// The default SCHED_FIFO priorities: the clock's above its members', so
/// that a release is never held back by a step's work.
constexpr int kClockPriority = 82;
constexpr int kMemberPriority = 80;

}  // namespace hydestoc::bus
