#include "engine/nn/gemm_backend.h"

#include <atomic>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#ifdef OHPRL_HAVE_ONEDNN
#include <immintrin.h>

#include <cstdint>
#include <cstring>
#include <dnnl.hpp>
#include <map>
#include <tuple>

#include "engine/core/deferred_signals.h"
// libgomp's, declared here: oneDNN's Debian build threads its products with OpenMP, and the
// compilers' omp.h differ (clang's comes in another package)
extern "C" void omp_set_num_threads(int);
#endif

namespace ohprl::nn {
namespace {

constexpr int kUnset = -1;
std::atomic<int> chosen{kUnset};

#ifdef OHPRL_HAVE_ONEDNN
// one OpenMP thread per calling thread, set once per thread: parallelism comes from the
// scheduler's workers, and each would otherwise start a team of its own on the same cores
void one_openmp_thread() {
  static thread_local const bool single_threaded = (omp_set_num_threads(1), true);
  (void)single_threaded;
}

// f32 -> bf16, rounded to nearest with ties to even (the instruction's rounding; the scalar tail
// does the same on the bits)
__attribute__((target("avx512f,avx512bw,avx512bf16"))) void to_bf16(const float* x,
                                                                    std::uint16_t* y,
                                                                    std::size_t n) {
  std::size_t i = 0;
  for (; i + 32 <= n; i += 32) {
    const __m512bh v = _mm512_cvtne2ps_pbh(_mm512_loadu_ps(x + i + 16), _mm512_loadu_ps(x + i));
    _mm512_storeu_si512(static_cast<void*>(y + i), reinterpret_cast<__m512i>(v));
  }
  for (; i < n; ++i) {
    std::uint32_t bits;
    std::memcpy(&bits, x + i, sizeof bits);
    bits += 0x7FFFu + ((bits >> 16) & 1u);
    y[i] = static_cast<std::uint16_t>(bits >> 16);
  }
}

// a column-major rows x cols matrix of leading dimension ld into a contiguous bf16 copy
void copy_bf16(const float* x, int rows, int cols, int ld, std::vector<std::uint16_t>& out) {
  out.resize(static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols));
  if (ld == rows) {
    to_bf16(x, out.data(), out.size());
    return;
  }
  for (int j = 0; j < cols; ++j) {
    to_bf16(x + static_cast<std::size_t>(j) * static_cast<std::size_t>(ld),
            out.data() + static_cast<std::size_t>(j) * static_cast<std::size_t>(rows),
            static_cast<std::size_t>(rows));
  }
}

// One thread's oneDNN engine, stream, bf16 scratch and matmul primitives, one per product shape
// (making a primitive costs far more than running one of these sizes).
struct Bf16Products {
  using Key = std::tuple<char, char, int, int, int, int, float, float>;
  struct Product {
    dnnl::matmul matmul;
    dnnl::memory src, weights, dst;  // made once; each call points them at its data
  };
  dnnl::engine engine{dnnl::engine::kind::cpu, 0};
  dnnl::stream stream{engine};
  std::vector<std::uint16_t> a, b;
  std::map<Key, Product> products;

  // oneDNN is row-major: the column-major c (m x n) is the row-major c^T = op(b)^T op(a)^T, with
  // op(b)^T the source (n x k) and op(a)^T the weights (k x m), both contiguous copies here
  Product& product(char ta, char tb, int m, int n, int k, int ldc, float alpha, float beta) {
    const Key key{ta, tb, m, n, k, ldc, alpha, beta};
    const auto found = products.find(key);
    if (found != products.end()) return found->second;
    using dims = dnnl::memory::dims;
    using type = dnnl::memory::data_type;
    Product p;
    // a stored m x k (N) or k x m (T), b stored k x n (N) or n x k (T), each contiguous
    const dnnl::memory::desc weights({k, m}, type::bf16, ta == 'N' ? dims{m, 1} : dims{1, k});
    const dnnl::memory::desc src({n, k}, type::bf16, tb == 'N' ? dims{k, 1} : dims{1, n});
    const dnnl::memory::desc dst({n, m}, type::f32, dims{ldc, 1});
    p.weights = dnnl::memory(weights, engine, DNNL_MEMORY_NONE);
    p.src = dnnl::memory(src, engine, DNNL_MEMORY_NONE);
    p.dst = dnnl::memory(dst, engine, DNNL_MEMORY_NONE);
    dnnl::primitive_attr attr;
    if (alpha != 1.0f) attr.set_output_scales(0, {alpha});
    if (beta != 0.0f) {
      dnnl::post_ops sum;
      sum.append_sum(beta);
      attr.set_post_ops(sum);
    }
    p.matmul = dnnl::matmul(
        dnnl::matmul::primitive_desc(dnnl::matmul::desc(src, weights, dst), attr, engine));
    return products.emplace(key, std::move(p)).first->second;
  }
};
#endif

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
  one_openmp_thread();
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

namespace {

bool cpu_has_bf16() {
#ifdef OHPRL_HAVE_ONEDNN
  static const bool has = __builtin_cpu_supports("avx512bf16") != 0;
  return has;
#else
  return false;
#endif
}

bool bf16_switched_off() {
  const char* value = std::getenv("OHPRL_BF16");
  return value != nullptr && std::string(value) == "off";
}

}  // namespace

bool bf16_products_available() {
  return cpu_has_bf16() && !bf16_switched_off();
}

void require_bf16_products(const std::string& who) {
#ifdef OHPRL_HAVE_ONEDNN
  if (bf16_switched_off()) {
    throw std::invalid_argument(who + ": bf16 is switched off here (OHPRL_BF16=off)");
  }
  if (!cpu_has_bf16()) {
    throw std::invalid_argument(who +
                                ": bf16 needs a CPU with AVX-512 BF16 instructions, and this "
                                "one has none (use fp32)");
  }
#else
  throw std::invalid_argument(who +
                              ": bf16 needs oneDNN, and this build has none (install "
                              "libdnnl-dev and rebuild, or use fp32)");
#endif
}

void onednn_bf16_gemm(char trans_a, char trans_b, int m, int n, int k, float alpha, const float* a,
                      int lda, const float* b, int ldb, float beta, float* c, int ldc) {
#ifdef OHPRL_HAVE_ONEDNN
  if (!cpu_has_bf16()) throw std::logic_error("onednn_bf16_gemm: no AVX-512 BF16 on this CPU");
  one_openmp_thread();
  static thread_local Bf16Products products;
  copy_bf16(a, trans_a == 'N' ? m : k, trans_a == 'N' ? k : m, lda, products.a);
  copy_bf16(b, trans_b == 'N' ? k : n, trans_b == 'N' ? n : k, ldb, products.b);
  Bf16Products::Product& p = products.product(trans_a, trans_b, m, n, k, ldc, alpha, beta);
  p.src.set_data_handle(products.b.data());
  p.weights.set_data_handle(products.a.data());
  p.dst.set_data_handle(c);
  // no signal handler during the product, as in onednn_sgemm
  const DeferredSignals deferred;
  p.matmul.execute(products.stream,
                   {{DNNL_ARG_SRC, p.src}, {DNNL_ARG_WEIGHTS, p.weights}, {DNNL_ARG_DST, p.dst}});
#else
  (void)trans_a, (void)trans_b, (void)m, (void)n, (void)k, (void)alpha, (void)a, (void)lda;
  (void)b, (void)ldb, (void)beta, (void)c, (void)ldc;
  throw std::logic_error("onednn_bf16_gemm: this build has no oneDNN");
#endif
}

}  // namespace ohprl::nn
