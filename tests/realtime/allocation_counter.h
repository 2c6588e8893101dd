#pragma once

// Counts the heap allocations this thread makes, for the tests that assert
// a steady step allocates nothing (docs/real-time.md, "Allocations and page
// faults"). allocation_counter.cpp replaces the global operator new and
// delete (every C++17 form) and interposes malloc, calloc, realloc and the
// aligned allocators over glibc's own (__libc_*), so that Eigen's, Simbody's
// and the C libraries' allocations are counted too. It replaces them for
// the whole binary: link it only into the test that needs it.

#include <cstdint>

namespace hydestoc::testing {

/// The allocations (new, malloc, calloc, realloc, aligned) this thread has
/// made since it started.
std::int64_t thread_allocations();

/// The allocations this thread makes between construction and stop() (or
/// now, while running).
class AllocationCount {
 public:
  AllocationCount() : start_(thread_allocations()) {}
  void stop() {
    if (stop_ < 0)
      stop_ = thread_allocations();
  }
  std::int64_t allocations() const { return (stop_ < 0 ? thread_allocations() : stop_) - start_; }

 private:
  std::int64_t start_;
  std::int64_t stop_ = -1;
};

}  // namespace hydestoc::testing
