#include "tests/realtime/allocation_counter.h"

#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <new>

// glibc's own allocator, which the interposed functions below forward to:
// every block comes from one heap, whoever frees it.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* block, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* block);
}

namespace {

// Initial-exec TLS of the executable: reading it allocates nothing, so
// malloc may count into it.
constinit thread_local std::int64_t allocations __attribute__((tls_model("initial-exec"))) = 0;

void* counted(void* block) {
  if (block)
    ++allocations;
  return block;
}

/// operator new's contract: retry through the new-handler, then throw.
template <typename Allocate>
void* new_block(Allocate allocate) {
  for (;;) {
    if (void* block = allocate())
      return block;
    const std::new_handler handler = std::get_new_handler();
    if (!handler)
      throw std::bad_alloc();
    handler();
  }
}

void* new_plain(std::size_t size) {
  return new_block([size] { return std::malloc(size == 0 ? 1 : size); });
}

void* new_aligned(std::size_t size, std::align_val_t alignment) {
  return new_block([=] {
    return counted(__libc_memalign(static_cast<std::size_t>(alignment), size == 0 ? 1 : size));
  });
}

}  // namespace

namespace hydestoc::testing {

std::int64_t thread_allocations() {
  return allocations;
}

}  // namespace hydestoc::testing

extern "C" {

void* malloc(std::size_t size) {
  return counted(__libc_malloc(size));
}
void* calloc(std::size_t count, std::size_t size) {
  return counted(__libc_calloc(count, size));
}
void* realloc(void* block, std::size_t size) {
  return counted(__libc_realloc(block, size));
}
void free(void* block) {
  __libc_free(block);
}
void* memalign(std::size_t alignment, std::size_t size) {
  return counted(__libc_memalign(alignment, size));
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  return counted(__libc_memalign(alignment, size));
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0)
    return EINVAL;
  void* block = counted(__libc_memalign(alignment, size));
  if (!block)
    return ENOMEM;
  *out = block;
  return 0;
}

}  // extern "C"

// Every replaceable global allocation and deallocation function of C++17.
void* operator new(std::size_t size) {
  return new_plain(size);
}
void* operator new[](std::size_t size) {
  return new_plain(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return std::malloc(size == 0 ? 1 : size);
}
void* operator new(std::size_t size, std::align_val_t alignment) {
  return new_aligned(size, alignment);
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  return new_aligned(size, alignment);
}
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return counted(__libc_memalign(static_cast<std::size_t>(alignment), size == 0 ? 1 : size));
}
void* operator new[](std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return counted(__libc_memalign(static_cast<std::size_t>(alignment), size == 0 ? 1 : size));
}

void operator delete(void* block) noexcept {
  __libc_free(block);
}
void operator delete[](void* block) noexcept {
  __libc_free(block);
}
void operator delete(void* block, const std::nothrow_t&) noexcept {
  __libc_free(block);
}
void operator delete[](void* block, const std::nothrow_t&) noexcept {
  __libc_free(block);
}
void operator delete(void* block, std::size_t) noexcept {
  __libc_free(block);
}
void operator delete[](void* block, std::size_t) noexcept {
  __libc_free(block);
}
void operator delete(void* block, std::align_val_t) noexcept {
  __libc_free(block);
}
void operator delete[](void* block, std::align_val_t) noexcept {
  __libc_free(block);
}
void operator delete(void* block, std::size_t, std::align_val_t) noexcept {
  __libc_free(block);
}
void operator delete[](void* block, std::size_t, std::align_val_t) noexcept {
  __libc_free(block);
}
void operator delete(void* block, std::align_val_t, const std::nothrow_t&) noexcept {
  __libc_free(block);
}
void operator delete[](void* block, std::align_val_t, const std::nothrow_t&) noexcept {
  __libc_free(block);
}
