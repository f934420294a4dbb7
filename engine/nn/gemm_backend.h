// Which library runs the networks' single-precision products. OpenBLAS is always there; oneDNN
// (when the build found it) reaches AVX-512 whatever OPENBLAS_CORETYPE pins OpenBLAS to, and is
// about twice as fast on the learner's products here (docs/performance.md). The choice is made
// once per process: OHPRL_GEMM=openblas|onednn in the environment, else the build's default.
// Double-precision products (the gradient checks) and matrix-vector products (batch-1
// inference: OpenBLAS's gemv is about three times faster here) always go through OpenBLAS.
#pragma once

#include <string>
#include <vector>

namespace ohprl::nn {

enum class GemmBackend { openblas, onednn };

/// The backends this build can run, its default first.
[[nodiscard]] std::vector<GemmBackend> available_gemm_backends();

[[nodiscard]] const char* gemm_backend_name(GemmBackend backend);

/// The backend named `name`; throws std::runtime_error naming `source` (where the name came
/// from, e.g. "OHPRL_GEMM") and the names this build accepts when there is none.
[[nodiscard]] GemmBackend parse_gemm_backend(const std::string& name, const std::string& source);

/// The backend products run on: set_gemm_backend's choice, else OHPRL_GEMM, else the default.
/// Throws (see parse_gemm_backend) when OHPRL_GEMM names no backend of this build.
[[nodiscard]] GemmBackend gemm_backend();

/// Runs every later single-precision product on `backend` (tests compare the backends).
void set_gemm_backend(GemmBackend backend);

/// c = alpha op(a) op(b) + beta c through oneDNN, on the calling thread only; column-major
/// operands with BLAS's leading dimensions and 'N'/'T' transposes.
void onednn_sgemm(char trans_a, char trans_b, int m, int n, int k, float alpha, const float* a,
                  int lda, const float* b, int ldb, float beta, float* c, int ldc);

/// Whether bf16 products can run here: a build with oneDNN on a CPU with AVX-512 BF16, and
/// OHPRL_BF16 not set to "off" in the environment (which makes bf16 refused, as on a CPU without).
[[nodiscard]] bool bf16_products_available();

/// Throws std::invalid_argument naming `who` (the setting that asked) and saying what is
/// missing when bf16 products cannot run here (no silent slow emulation).
void require_bf16_products(const std::string& who);

/// c = alpha op(a) op(b) + beta c with a and b rounded to bf16 (to nearest, ties to even) and
/// fp32 accumulation, through oneDNN's matmul, on the calling thread only; the operands as
/// onednn_sgemm's. The primitives are made once per shape and thread, the bf16 copies live in
/// the thread's scratch. Requires bf16_products_available().
void onednn_bf16_gemm(char trans_a, char trans_b, int m, int n, int k, float alpha, const float* a,
                      int lda, const float* b, int ldb, float beta, float* c, int ldc);

}  // namespace ohprl::nn
