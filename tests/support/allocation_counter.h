// Counts heap allocations (malloc and everything built on it: operator new, Eigen's aligned
// allocations, std::vector) while a scope is open. Link tests/support/allocation_counter.cc
// into a test executable of its own: it replaces the process's allocator entry points (or,
// under AddressSanitizer, installs the sanitizer's allocation hook).
#pragma once

#include <cstdint>

namespace ohprl::testing {

/// Allocations counted since the last reset, on every thread.
std::int64_t allocations_counted();

/// Counts while alive.
class CountAllocations {
 public:
  CountAllocations();
  ~CountAllocations();
  CountAllocations(const CountAllocations&) = delete;
  CountAllocations& operator=(const CountAllocations&) = delete;
  [[nodiscard]] std::int64_t count() const { return allocations_counted(); }
};

}  // namespace ohprl::testing
