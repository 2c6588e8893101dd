#include "sim/base/parallel_for.h"

#include <algorithm>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace hydestoc {

void parallel_for(std::size_t count, int jobs,
                  const std::function<void(int worker, std::size_t i)>& body) {
  std::mutex mutex;
  std::size_t next = 0;
  std::exception_ptr failure;
  const auto work = [&](int worker) {
    for (;;) {
      std::size_t i = 0;
      {
        const std::lock_guard lock(mutex);
        if (next == count || failure)
          return;
        i = next++;
      }
      try {
        body(worker, i);
      } catch (...) {
        const std::lock_guard lock(mutex);
        if (!failure)
          failure = std::current_exception();
      }
    }
  };
  const int threads = static_cast<int>(std::min<std::size_t>(std::max(jobs, 1), count));
  std::vector<std::thread> others;
  for (int w = 1; w < threads; ++w)
    others.emplace_back(work, w);
  work(0);
  for (std::thread& t : others)
    t.join();
  if (failure)
    std::rethrow_exception(failure);
}

}  // namespace hydestoc
