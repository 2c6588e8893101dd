#pragma once

// Work spread over threads for the tools whose results must not depend on
// the thread count: each index is one piece of work whose result depends on
// the index alone, written to a slot of its own.

#include <cstddef>
#include <functional>

namespace hydestoc {

/// Calls body(worker, i) once for every i in [0, count), on min(jobs, count)
/// threads (the calling thread is worker 0). Which worker takes which index
/// is left to timing, so a worker may keep state of its own (a rig) but a
/// result must depend on i alone. Once a body throws, no new index starts;
/// the first exception is rethrown when every worker has stopped.
void parallel_for(std::size_t count, int jobs,
                  const std::function<void(int worker, std::size_t i)>& body);

}  // namespace hydestoc
