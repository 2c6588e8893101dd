#include "components/bus/real_time.h"

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <malloc.h>
#include <sched.h>
#include <spdlog/spdlog.h>
#include <sys/mman.h>
#include <sys/resource.h>

#include <cerrno>
#include <cstring>
#include <memory>

#include "components/bus/cyclone_threads.h"
#include "sim/base/input_error.h"

namespace hydestoc::bus {
namespace {

constexpr std::size_t kStackBytes = 512 * 1024;
constexpr std::size_t kHeapBytes = 32 * 1024 * 1024;

std::string limit_text(int resource) {
  rlimit limit{};
  if (getrlimit(resource, &limit) != 0)
    return "unknown";
  return limit.rlim_cur == RLIM_INFINITY ? "unlimited" : fmt::format("{}", limit.rlim_cur);
}

[[noreturn]] void refused(const std::string& what, int error, const std::string& limit) {
  throw InputError(
      fmt::format("--rt: the system refused {} ({}; {})", what, std::strerror(error), limit));
}

/// Touches a stack deeper than a step needs, so its pages are there.
void prefault_stack() {
  char stack[kStackBytes];
  std::memset(stack, 0, sizeof(stack));
  asm volatile("" : : "r"(stack) : "memory");  // the writes are kept
}

/// Keeps freed memory in the process and touches a heap larger than a
/// step's work, so a steady step's allocations (if any) take no fault.
void prefault_heap() {
  mallopt(M_TRIM_THRESHOLD, -1);
  mallopt(M_MMAP_MAX, 0);
  const std::unique_ptr<char[]> heap(new char[kHeapBytes]);
  for (std::size_t i = 0; i < kHeapBytes; i += 4096)
    static_cast<volatile char*>(heap.get())[i] = 0;
}

}  // namespace

void add_real_time_options(CLI::App& app, RealTimeOptions& o, int default_priority) {
  o.priority = default_priority;
  app.add_flag("--rt", o.enabled,
               "real-time mode: SCHED_FIFO, memory locked and pre-faulted (refused, exit 2, "
               "where the system does not allow it)");
  app.add_option("--rt-priority", o.priority, "with --rt: the SCHED_FIFO priority")
      ->capture_default_str();
  app.add_option("--rt-cpus", o.cpus, "with --rt: the CPUs to run on, e.g. 1 or 0,1")
      ->delimiter(',');
}

void lock_memory() {
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    refused("locking its memory (mlockall)", errno,
            fmt::format("RLIMIT_MEMLOCK is {} bytes", limit_text(RLIMIT_MEMLOCK)));
  }
  prefault_stack();
  prefault_heap();
}

void enter_real_time(const RealTimeOptions& o) {
  if (!o.enabled) {
    if (!o.cpus.empty())
      throw InputError("--rt-cpus: only with --rt");
    return;
  }
  const int lowest = sched_get_priority_min(SCHED_FIFO);
  const int highest = sched_get_priority_max(SCHED_FIFO);
  if (o.priority < lowest || o.priority > highest) {
    throw InputError(
        fmt::format("--rt-priority: expected a SCHED_FIFO priority in [{}, {}], got {}", lowest,
                    highest, o.priority));
  }
  if (!o.cpus.empty()) {
    cpu_set_t set;
    CPU_ZERO(&set);
    for (int cpu : o.cpus) {
      if (cpu < 0 || cpu >= CPU_SETSIZE)
        throw InputError(fmt::format("--rt-cpus: {} is no CPU", cpu));
      CPU_SET(cpu, &set);
    }
    if (sched_setaffinity(0, sizeof(set), &set) != 0)
      refused(fmt::format("CPUs {}", fmt::join(o.cpus, ",")), errno, "see sched_setaffinity(2)");
  }
  const sched_param param{.sched_priority = o.priority};
  if (sched_setscheduler(0, SCHED_FIFO, &param) != 0) {
    refused(fmt::format("SCHED_FIFO at priority {}", o.priority), errno,
            fmt::format("RLIMIT_RTPRIO is {}", limit_text(RLIMIT_RTPRIO)));
  }
  lock_memory();
  spdlog::info("real-time mode: SCHED_FIFO priority {}, CPUs {}, memory locked", o.priority,
               o.cpus.empty() ? std::string("any") : fmt::format("{}", fmt::join(o.cpus, ",")));
  configure_cyclone_threads(o.priority);
}

}  // namespace hydestoc::bus
