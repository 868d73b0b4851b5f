#pragma once
// Counts heap allocations made by this process: every global operator new and,
// outside sanitizer builds (whose runtime owns malloc), every malloc, calloc,
// realloc and aligned allocation. Used to prove the heap-free core allocates nothing.

#include <cstddef>

namespace coop::test {

/// Number of allocations since the process started.
std::size_t allocationCount();

/// True when malloc-family calls are counted too (not only operator new).
bool countsMalloc();

/// Counts the allocations made while an instance is alive.
class AllocationScope {
 public:
  AllocationScope() : start_(allocationCount()) {}
  std::size_t count() const { return allocationCount() - start_; }

 private:
  std::size_t start_;
};

}  // namespace coop::test
