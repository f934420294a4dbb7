#include "engine/nn/gemm.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <type_traits>

#include "engine/nn/gemm_backend.h"

// OpenBLAS's CBLAS entry points, declared here so the build does not depend on which
// implementation Debian's cblas.h alternative points at (we link OpenBLAS itself).
extern "C" {
void cblas_sgemm(int order, int trans_a, int trans_b, int m, int n, int k, float alpha,
                 const float* a, int lda, const float* b, int ldb, float beta, float* c, int ldc);
void cblas_dgemm(int order, int trans_a, int trans_b, int m, int n, int k, double alpha,
                 const double* a, int lda, const double* b, int ldb, double beta, double* c,
                 int ldc);
void cblas_sgemv(int order, int trans, int m, int n, float alpha, const float* a, int lda,
                 const float* x, int incx, float beta, float* y, int incy);
void cblas_dgemv(int order, int trans, int m, int n, double alpha, const double* a, int lda,
                 const double* x, int incx, double beta, double* y, int incy);
}

namespace ohprl::nn {
namespace {

constexpr int kColumnMajor = 102, kNoTrans = 111, kTrans = 112;
thread_local GemmRecorder* active_recorder = nullptr;

void blas(int ta, int tb, int m, int n, int k, float alpha, const float* a, int lda, const float* b,
          int ldb, float beta, float* c, int ldc) {
  cblas_sgemm(kColumnMajor, ta, tb, m, n, k, alpha, a, lda, b, ldb, beta, c, ldc);
}
void blas(int ta, int tb, int m, int n, int k, double alpha, const double* a, int lda,
          const double* b, int ldb, double beta, double* c, int ldc) {
  cblas_dgemm(kColumnMajor, ta, tb, m, n, k, alpha, a, lda, b, ldb, beta, c, ldc);
}

void blas_gemv(int trans, int m, int n, float alpha, const float* a, int lda, const float* x,
               int incx, float beta, float* y, int incy) {
  cblas_sgemv(kColumnMajor, trans, m, n, alpha, a, lda, x, incx, beta, y, incy);
}
void blas_gemv(int trans, int m, int n, double alpha, const double* a, int lda, const double* x,
               int incx, double beta, double* y, int incy) {
  cblas_dgemv(kColumnMajor, trans, m, n, alpha, a, lda, x, incx, beta, y, incy);
}

}  // namespace

const char* precision_name(Precision precision) {
  return precision == Precision::bf16 ? "bf16" : "fp32";
}

Precision parse_precision(const std::string& name, const std::string& source) {
  if (name == "fp32") return Precision::fp32;
  if (name == "bf16") return Precision::bf16;
  throw std::invalid_argument(source + ": no precision '" + name + "' (fp32 or bf16)");
}

template <class T>
void gemm(Op op_a, Op op_b, T alpha, const ConstMatrixRef<T>& a, const ConstMatrixRef<T>& b, T beta,
          MatrixRef<T> c, Precision precision) {
  const Eigen::Index m = op_a == Op::none ? a.rows() : a.cols();
  const Eigen::Index k = op_a == Op::none ? a.cols() : a.rows();
  const Eigen::Index kb = op_b == Op::none ? b.rows() : b.cols();
  const Eigen::Index n = op_b == Op::none ? b.cols() : b.rows();
  if (k != kb || c.rows() != m || c.cols() != n) {
    throw std::invalid_argument("gemm: (" + std::to_string(m) + "x" + std::to_string(k) +
                                ") times (" + std::to_string(kb) + "x" + std::to_string(n) +
                                ") into (" + std::to_string(c.rows()) + "x" +
                                std::to_string(c.cols()) + ")");
  }
  if constexpr (!std::is_same_v<T, float>) {
    if (precision != Precision::fp32) {
      throw std::logic_error("gemm: bf16 products are single precision only");
    }
  }
  if (active_recorder != nullptr) {
    active_recorder->add({op_a, op_b, m, n, k, sizeof(T) == sizeof(float), precision});
  }
  if (m == 0 || n == 0) return;
  if (k == 0) {  // BLAS leaves C alone when k is 0; the product is zero
    if (beta == T(0))
      c.setZero();
    else
      c *= beta;
    return;
  }
  // leading dimensions must be at least 1 even for empty operands
  const auto ld = [](Eigen::Index stride, Eigen::Index rows) {
    return static_cast<int>(std::max<Eigen::Index>({stride, rows, 1}));
  };
  // one column or one row: a matrix-vector product (sgemm's packing costs more than it saves)
  if (n == 1 && c.cols() == 1) {  // c = alpha op(a) x + beta c, x a column of b or a row of b^T
    const int incx =
        op_b == Op::none ? 1 : static_cast<int>(std::max<Eigen::Index>(b.outerStride(), 1));
    blas_gemv(op_a == Op::none ? kNoTrans : kTrans, static_cast<int>(a.rows()),
              static_cast<int>(a.cols()), alpha, a.data(), ld(a.outerStride(), a.rows()), b.data(),
              incx, beta, c.data(), 1);
    return;
  }
  if (m == 1) {  // c^T = alpha op(b)^T x + beta c^T, x the row op(a)
    const int incx =
        op_a == Op::none ? static_cast<int>(std::max<Eigen::Index>(a.outerStride(), 1)) : 1;
    blas_gemv(op_b == Op::none ? kTrans : kNoTrans, static_cast<int>(b.rows()),
              static_cast<int>(b.cols()), alpha, b.data(), ld(b.outerStride(), b.rows()), a.data(),
              incx, beta, c.data(), static_cast<int>(ld(c.outerStride(), c.rows())));
    return;
  }
  // matrix-vector products stay on OpenBLAS's gemv above (batch-1 inference: 3 us against
  // oneDNN's 11, learner_bench)
  if constexpr (std::is_same_v<T, float>) {
    if (precision == Precision::bf16) {
      onednn_bf16_gemm(
          op_a == Op::none ? 'N' : 'T', op_b == Op::none ? 'N' : 'T', static_cast<int>(m),
          static_cast<int>(n), static_cast<int>(k), alpha, a.data(), ld(a.outerStride(), a.rows()),
          b.data(), ld(b.outerStride(), b.rows()), beta, c.data(), ld(c.outerStride(), c.rows()));
      return;
    }
    if (gemm_backend() == GemmBackend::onednn) {
      onednn_sgemm(op_a == Op::none ? 'N' : 'T', op_b == Op::none ? 'N' : 'T', static_cast<int>(m),
                   static_cast<int>(n), static_cast<int>(k), alpha, a.data(),
                   ld(a.outerStride(), a.rows()), b.data(), ld(b.outerStride(), b.rows()), beta,
                   c.data(), ld(c.outerStride(), c.rows()));
      return;
    }
  }
  blas(op_a == Op::none ? kNoTrans : kTrans, op_b == Op::none ? kNoTrans : kTrans,
       static_cast<int>(m), static_cast<int>(n), static_cast<int>(k), alpha, a.data(),
       ld(a.outerStride(), a.rows()), b.data(), ld(b.outerStride(), b.rows()), beta, c.data(),
       ld(c.outerStride(), c.rows()));
}

template void gemm<float>(Op, Op, float, const ConstMatrixRef<float>&, const ConstMatrixRef<float>&,
                          float, MatrixRef<float>, Precision);
template void gemm<double>(Op, Op, double, const ConstMatrixRef<double>&,
                           const ConstMatrixRef<double>&, double, MatrixRef<double>, Precision);

GemmRecorder::GemmRecorder() : previous_(active_recorder) {
  active_recorder = this;
}
GemmRecorder::~GemmRecorder() {
  active_recorder = previous_;
}

GemmReplay::GemmReplay(std::vector<GemmShape> shapes) : shapes_(std::move(shapes)) {
  for (const GemmShape& s : shapes_) {
    Operands o;
    const Eigen::Index ar = s.op_a == Op::none ? s.m : s.k, ac = s.op_a == Op::none ? s.k : s.m;
    const Eigen::Index br = s.op_b == Op::none ? s.k : s.n, bc = s.op_b == Op::none ? s.n : s.k;
    if (s.single_precision) {
      o.a = Eigen::MatrixXf::Random(ar, ac);
      o.b = Eigen::MatrixXf::Random(br, bc);
      o.c = Eigen::MatrixXf::Zero(s.m, s.n);
    } else {
      o.ad = Eigen::MatrixXd::Random(ar, ac);
      o.bd = Eigen::MatrixXd::Random(br, bc);
      o.cd = Eigen::MatrixXd::Zero(s.m, s.n);
    }
    operands_.push_back(std::move(o));
  }
}

void GemmReplay::run() {
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    const GemmShape& s = shapes_[i];
    Operands& o = operands_[i];
    if (s.single_precision) {
      gemm<float>(s.op_a, s.op_b, 1.0f, o.a, o.b, 0.0f, o.c, s.precision);
    } else {
      gemm<double>(s.op_a, s.op_b, 1.0, o.ad, o.bd, 0.0, o.cd);
    }
  }
}

double GemmReplay::flops() const {
  double total = 0;
  for (const GemmShape& s : shapes_) total += s.flops();
  return total;
}

}  // namespace ohprl::nn
