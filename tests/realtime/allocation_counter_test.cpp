// The allocation counter counts what it promises: every form of new, the C
// allocators and Eigen's, and this thread's only.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#include <thread>

#include "tests/realtime/allocation_counter.h"

namespace hydestoc::testing {
namespace {

/// Keeps `block` from being optimised away with its allocation.
void* kept(void* block) {
  asm volatile("" : : "r"(block) : "memory");
  return block;
}

TEST(AllocationCounter, CountsNewMallocAndEigen) {
  struct alignas(64) Wide {
    char bytes[64];
  };
  AllocationCount count;
  ::operator delete(kept(::operator new(8)));
  ::operator delete[](kept(::operator new[](8)));
  ::operator delete(kept(::operator new(8, std::nothrow)));
  ::operator delete (kept(::operator new (sizeof(Wide), std::align_val_t{alignof(Wide)})),
                     std::align_val_t{alignof(Wide)});
  std::free(kept(std::malloc(16)));
  std::free(kept(std::calloc(2, 8)));
  std::free(kept(std::realloc(kept(std::malloc(8)), 4096)));  // two
  std::free(kept(std::aligned_alloc(64, 64)));
  void* aligned = nullptr;
  ASSERT_EQ(posix_memalign(&aligned, 64, 64), 0);
  std::free(kept(aligned));
  Eigen::VectorXf v = Eigen::VectorXf::Zero(100);
  kept(v.data());
  count.stop();
  EXPECT_EQ(count.allocations(), 11);
}

TEST(AllocationCounter, CountsThisThreadsOnly) {
  std::atomic<int> phase{0};
  std::atomic<std::int64_t> others{0};
  std::thread other([&] {
    while (phase.load() == 0) {
    }
    AllocationCount own;
    for (int i = 0; i < 1000; ++i)
      ::operator delete(kept(::operator new(32)));
    others = own.allocations();
    phase = 2;
  });
  AllocationCount quiet;
  phase = 1;
  while (phase.load() != 2) {
  }
  quiet.stop();
  other.join();
  EXPECT_EQ(others.load(), 1000);
  EXPECT_EQ(quiet.allocations(), 0);
}

}  // namespace
}  // namespace hydestoc::testing
