// Every matrix product of the networks goes through gemm(): C = alpha op(A) op(B) + beta C on
// column-major operands, straight to the chosen backend (gemm_backend.h: OpenBLAS or oneDNN)
// with no temporary and no zero-fill. One entry point lets a benchmark record the exact
// products of a learner step (GemmRecorder) and replay them alone on each backend, which is the
// yardstick for the networks' own overhead.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace ohprl::nn {

template <class T>
using MatrixRef = Eigen::Ref<Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>>;
template <class T>
using ConstMatrixRef = Eigen::Ref<const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>>;

enum class Op : std::uint8_t { none, transpose };

/// What a single-precision product multiplies: fp32 values, or their bf16 roundings (8-bit
/// mantissa) accumulated in fp32 (gemm_backend.h: oneDNN, on a CPU with AVX-512 BF16).
enum class Precision : std::uint8_t { fp32, bf16 };

[[nodiscard]] const char* precision_name(Precision precision);
/// "fp32" or "bf16"; throws std::invalid_argument naming `source` otherwise.
[[nodiscard]] Precision parse_precision(const std::string& name, const std::string& source);

/// c = alpha op(a) op(b) + beta c; c must already have the product's shape (beta 0 ignores its
/// contents). Throws std::invalid_argument when the shapes do not agree. With Precision::bf16 a
/// single-precision matrix-matrix product rounds a and b to bf16 and accumulates in fp32;
/// matrix-vector products (batch-1 inference) stay fp32. Double-precision products refuse bf16.
template <class T>
void gemm(Op op_a, Op op_b, T alpha, const ConstMatrixRef<T>& a, const ConstMatrixRef<T>& b, T beta,
          MatrixRef<T> c, Precision precision = Precision::fp32);

/// One recorded product: (m x k) times (k x n).
struct GemmShape {
  Op op_a, op_b;
  Eigen::Index m, n, k;
  bool single_precision;
  Precision precision = Precision::fp32;
  [[nodiscard]] double flops() const { return 2.0 * double(m) * double(n) * double(k); }
};

/// While alive, records every gemm() this thread calls (the learner's systems run their
/// products on the calling thread, or on workers that each record into their own recorder).
class GemmRecorder {
 public:
  GemmRecorder();
  ~GemmRecorder();
  GemmRecorder(const GemmRecorder&) = delete;
  GemmRecorder& operator=(const GemmRecorder&) = delete;
  [[nodiscard]] const std::vector<GemmShape>& shapes() const noexcept { return shapes_; }
  void clear() { shapes_.clear(); }
  void add(const GemmShape& shape) { shapes_.push_back(shape); }

 private:
  GemmRecorder* previous_;
  std::vector<GemmShape> shapes_;
};

/// Runs the shapes once through BLAS on scratch operands (the benchmark's yardstick).
class GemmReplay {
 public:
  explicit GemmReplay(std::vector<GemmShape> shapes);
  void run();
  [[nodiscard]] double flops() const;

 private:
  struct Operands {
    Eigen::MatrixXf a, b, c;
    Eigen::MatrixXd ad, bd, cd;
  };
  std::vector<GemmShape> shapes_;
  std::vector<Operands> operands_;
};

}  // namespace ohprl::nn
