// Asynchronous signals held back from one thread while a DeferredSignals lives on it: Ctrl-C,
// SIGTERM and the like wait, pending, until the outermost one ends; the faults a bug raises
// (SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGTRAP, SIGABRT) stay deliverable. oneDNN's AVX-512 sgemm
// points the stack pointer into its heap buffer, so no handler may run on a thread inside it
// (engine/nn/gemm_backend.cc). Masking costs two system calls (2 us a pair here); a learner
// iteration runs 224 products, so the update phase defers signals once per system and chunk,
// and the products inside only count the nesting.
#pragma once

namespace ohprl {

class DeferredSignals {
 public:
  DeferredSignals() noexcept;
  ~DeferredSignals();
  DeferredSignals(const DeferredSignals&) = delete;
  DeferredSignals& operator=(const DeferredSignals&) = delete;

  /// Whether this thread holds the asynchronous signals back now.
  [[nodiscard]] static bool active() noexcept;
};

}  // namespace ohprl
