// How a network pass may spread over the executor's workers.
#pragma once

#include "engine/core/parallel_for.h"

namespace ohprl::nn {

struct Execution {
  const ParallelFor* parallel = nullptr;  // null: every job runs here, in order
  /// Column blocks a batch is cut into, each an independent job. Results depend on this number
  /// (floating-point sums are taken per block, then in block order), never on the worker count.
  int chunks = 1;
};

}  // namespace ohprl::nn
