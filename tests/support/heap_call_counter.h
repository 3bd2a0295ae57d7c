#pragma once
// Counts every call into the C heap of a test program: malloc, calloc, realloc and the aligned
// allocators, whoever makes them (operator new, which allocation_counter.h routes to malloc, and
// C code or libraries that never go through operator new, such as Bullet's btAlignedAlloc). It
// replaces those functions with counting ones that forward to glibc's, so include it in exactly
// one source file of a test executable. Address-sanitized builds keep their own allocator: there
// the count stays 0 and only allocation_counter.h counts.

#include <atomic>
#include <cerrno>
#include <cstddef>

namespace slip::testing_support {

inline std::atomic<long>& HeapCallCounter() {
  static std::atomic<long> count{0};
  return count;
}

/// Heap calls since the program started.
inline long HeapCalls() { return HeapCallCounter().load(); }

}  // namespace slip::testing_support

#if !defined(__SANITIZE_ADDRESS__)
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);

void* malloc(std::size_t size) {
  ++slip::testing_support::HeapCallCounter();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) {
  ++slip::testing_support::HeapCallCounter();
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) {
  ++slip::testing_support::HeapCallCounter();
  return __libc_realloc(p, size);
}
void* memalign(std::size_t alignment, std::size_t size) {
  ++slip::testing_support::HeapCallCounter();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  ++slip::testing_support::HeapCallCounter();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  ++slip::testing_support::HeapCallCounter();
  if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) return EINVAL;
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
}
#endif
