#pragma once
// Counts every heap allocation of a test program (for "Step never allocates" checks). It replaces the
// global operator new/delete, so include it in exactly one source file of a test executable.

#include <atomic>
#include <cstdlib>
#include <new>

namespace slip::testing_support {

inline std::atomic<long>& AllocationCounter() {
  static std::atomic<long> count{0};
  return count;
}

/// Allocations since the program started.
inline long Allocations() { return AllocationCounter().load(); }

}  // namespace slip::testing_support

[[gnu::noinline]] void* operator new(std::size_t size) {
  ++slip::testing_support::AllocationCounter();
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
