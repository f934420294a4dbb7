#include "engine/nn/gemm_backend.h"

#include <atomic>
#include <cstdlib>
#include <stdexcept>

#ifdef OHPRL_HAVE_ONEDNN
#include <dnnl.h>

#include "engine/core/deferred_signals.h"
// libgomp's, declared here: oneDNN's Debian build threads its products with OpenMP, and the
// compilers' omp.h differ (clang's comes in another package)
extern "C" void omp_set_num_threads(int);
#endif

namespace ohprl::nn {
namespace {

constexpr int kUnset = -1;
std::atomic<int> chosen{kUnset};

}  // namespace

std::vector<GemmBackend> available_gemm_backends() {
#ifdef OHPRL_HAVE_ONEDNN
  return {GemmBackend::onednn, GemmBackend::openblas};
#else
  return {GemmBackend::openblas};
#endif
}

const char* gemm_backend_name(GemmBackend backend) {
  switch (backend) {
    case GemmBackend::openblas:
      return "openblas";
    case GemmBackend::onednn:
      return "onednn";
  }
  return "?";
}

GemmBackend parse_gemm_backend(const std::string& name, const std::string& source) {
  std::string accepted;
  for (GemmBackend backend : available_gemm_backends()) {
    if (name == gemm_backend_name(backend)) return backend;
    accepted += std::string(accepted.empty() ? "" : ", ") + gemm_backend_name(backend);
  }
  throw std::runtime_error(source + ": no matrix-product backend '" + name +
                           "' in this build (it has: " + accepted + ")");
}

GemmBackend gemm_backend() {
  int backend = chosen.load(std::memory_order_relaxed);
  if (backend == kUnset) {
    const char* name = std::getenv("OHPRL_GEMM");
    const GemmBackend from_environment = name != nullptr && *name != '\0'
                                             ? parse_gemm_backend(name, "OHPRL_GEMM")
                                             : available_gemm_backends().front();
    backend = static_cast<int>(from_environment);
    int expected = kUnset;  // a concurrent first call or set_gemm_backend may have won
    if (!chosen.compare_exchange_strong(expected, backend)) backend = expected;
  }
  return static_cast<GemmBackend>(backend);
}

void set_gemm_backend(GemmBackend backend) {
  (void)parse_gemm_backend(gemm_backend_name(backend), "set_gemm_backend");  // built in?
  chosen.store(static_cast<int>(backend));
}

void onednn_sgemm(char trans_a, char trans_b, int m, int n, int k, float alpha, const float* a,
                  int lda, const float* b, int ldb, float beta, float* c, int ldc) {
#ifdef OHPRL_HAVE_ONEDNN
  // one OpenMP thread per calling thread: parallelism comes from the scheduler's workers, and
  // each would otherwise start a team of its own on the same cores
  static thread_local const bool single_threaded = (omp_set_num_threads(1), true);
  (void)single_threaded;
  // No signal handler may run on this thread during the product: oneDNN's AVX-512 sgemm kernel
  // points the stack pointer into its heap buffer, so a handler's frame would be written over
  // the heap (oneDNN issue #4845; Ctrl-C during training corrupted it here). Signals that come
  // meanwhile wait until the product is done (or the learner's system that runs it: then this
  // only counts the nesting); the faults a bug would raise stay deliverable.
  dnnl_status_t status;
  {
    const DeferredSignals deferred;
    // oneDNN is row-major: the column-major c (m x n) is the row-major c^T = op(b)^T op(a)^T
    status = dnnl_sgemm(trans_b, trans_a, n, m, k, alpha, b, ldb, a, lda, beta, c, ldc);
  }
  if (status != dnnl_success) {
    throw std::runtime_error("oneDNN sgemm failed (status " + std::to_string(int(status)) + ")");
  }
#else
  (void)trans_a, (void)trans_b, (void)m, (void)n, (void)k, (void)alpha, (void)a, (void)lda;
  (void)b, (void)ldb, (void)beta, (void)c, (void)ldc;
  throw std::logic_error("onednn_sgemm: this build has no oneDNN");
#endif
}

}  // namespace ohprl::nn
