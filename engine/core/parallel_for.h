// The executor's data-parallel loop, as systems and the networks see it: the serial executor
// gives none (callers loop themselves), the tbb executor runs chunks on its arena's workers.
#pragma once

#include <cstddef>

#include "engine/core/function_ref.h"

namespace ohprl {

/// Runs [0, n) in chunks of at least `grain`, possibly on several workers.
class ParallelFor {
 public:
  virtual ~ParallelFor() = default;
  virtual void run(std::size_t n, std::size_t grain,
                   FunctionRef<void(std::size_t, std::size_t)> chunk) const = 0;
};

/// Calls body(i) for i in [0, n): on the workers of `parallel` when given, else in order here.
template <class Body>
void for_each_index(const ParallelFor* parallel, std::size_t n, Body&& body) {
  auto chunk = [&body](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) body(i);
  };
  if (parallel == nullptr || n <= 1) {
    chunk(0, n);
  } else {
    parallel->run(n, 1, chunk);
  }
}

}  // namespace ohprl
