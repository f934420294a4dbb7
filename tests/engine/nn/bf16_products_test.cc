// bf16 products (gemm.h's Precision::bf16): exactly the fp32-accumulated products of the inputs
// rounded to bf16, within the bound bf16's 8-bit mantissa gives against the fp32 product, the
// same bits run to run and thread to thread, a network's outputs and gradients near fp32's, and
// a clear refusal where the CPU cannot run them. Skipped where it cannot (CI's CPU may lack
// AVX-512 BF16); the refusal is tested everywhere.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>

#include "engine/core/random.h"
#include "engine/nn/gemm.h"
#include "engine/nn/gemm_backend.h"
#include "engine/nn/mlp.h"

namespace ohprl::nn {
namespace {

constexpr double kBf16Unit = 1.0 / 256;         // 2^-8: bf16's unit roundoff (8-bit mantissa)
constexpr double kFp32Unit = 1.0 / 16777216.0;  // 2^-24

// round to nearest, ties to even, on the bits: an implementation apart from the library's
double bf16(float x) {
  std::uint32_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits += 0x7FFFu + ((bits >> 16) & 1u);
  bits &= 0xFFFF0000u;
  float y;
  std::memcpy(&y, &bits, sizeof y);
  return y;
}

Matrix<float> random_matrix(RandomStream& rng, Eigen::Index rows, Eigen::Index cols) {
  Matrix<float> m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = float(rng.uniform(-2, 2));
  return m;
}

struct Case {
  Op op_a, op_b;
  Eigen::Index m, n, k;
  float alpha, beta;
};

// alpha op(a) op(b) + beta c0 in double, each input first passed through `round`, and the
// same over |.| (the scale the error bounds multiply)
template <class Round>
void reference(const Case& t, const Matrix<float>& a, const Matrix<float>& b,
               const Matrix<float>& c0, Round round, Eigen::MatrixXd& value,
               Eigen::MatrixXd& scale) {
  value.setZero(t.m, t.n);
  scale.setZero(t.m, t.n);
  for (Eigen::Index i = 0; i < t.m; ++i) {
    for (Eigen::Index j = 0; j < t.n; ++j) {
      double sum = 0, abs_sum = 0;
      for (Eigen::Index l = 0; l < t.k; ++l) {
        const double x = round(t.op_a == Op::none ? a(i, l) : a(l, i));
        const double y = round(t.op_b == Op::none ? b(l, j) : b(j, l));
        sum += x * y;
        abs_sum += std::abs(x * y);
      }
      value(i, j) = t.alpha * sum + t.beta * double(c0(i, j));
      scale(i, j) = std::abs(t.alpha) * abs_sum + std::abs(t.beta * double(c0(i, j)));
    }
  }
}

const Case kCases[] = {
    {Op::none, Op::none, 256, 128, 256, 1.0f, 0.0f},      // the learner's forward product
    {Op::none, Op::transpose, 256, 39, 128, 1.0f, 1.0f},  // a weight gradient, accumulated
    {Op::transpose, Op::none, 39, 128, 256, 1.0f, 0.0f},  // an input gradient
    {Op::transpose, Op::transpose, 17, 33, 65, 0.5f, -2.0f},
};

// one case's random operands, c0 the product's prior contents, and c the bf16 product
struct Product {
  Matrix<float> a, b, c0, c;
};
Product bf16_product(const Case& t, RandomStream& rng) {
  Product p;
  p.a = t.op_a == Op::none ? random_matrix(rng, t.m, t.k) : random_matrix(rng, t.k, t.m);
  p.b = t.op_b == Op::none ? random_matrix(rng, t.k, t.n) : random_matrix(rng, t.n, t.k);
  p.c0 = random_matrix(rng, t.m, t.n);
  p.c = p.c0;
  gemm<float>(t.op_a, t.op_b, t.alpha, p.a, p.b, t.beta, p.c, Precision::bf16);
  return p;
}

TEST(Bf16Products, AreTheFp32AccumulatedProductsOfTheInputsRoundedToBf16) {
  if (!bf16_products_available()) GTEST_SKIP() << "no bf16 products on this machine";
  RandomStream rng(3);
  for (const Case& t : kCases) {
    const auto [a, b, c0, c] = bf16_product(t, rng);
    Eigen::MatrixXd exact, scale;
    reference(t, a, b, c0, bf16, exact, scale);
    // products of two bf16 values are exact in fp32 (8 + 8 <= 24 bits): only the k-term fp32
    // accumulation, the scaling and beta's term round
    for (Eigen::Index i = 0; i < c.size(); ++i) {
      const double bound = (double(t.k) + 3) * kFp32Unit * scale.data()[i] + 1e-30;
      ASSERT_LE(std::abs(double(c.data()[i]) - exact.data()[i]), bound)
          << "m " << t.m << " n " << t.n << " k " << t.k << " element " << i;
    }
  }
}

TEST(Bf16Products, StayWithinTheBoundOfBf16sMantissaAgainstTheFp32Product) {
  if (!bf16_products_available()) GTEST_SKIP() << "no bf16 products on this machine";
  RandomStream rng(4);
  for (const Case& t : kCases) {
    const auto [a, b, c0, c] = bf16_product(t, rng);
    Eigen::MatrixXd exact, scale;
    reference(
        t, a, b, c0, [](float x) { return double(x); }, exact, scale);
    // each input off by at most u = 2^-8 relative, so each term by 2u + u^2; then fp32's sums
    double worst = 0;
    for (Eigen::Index i = 0; i < c.size(); ++i) {
      const double error = std::abs(double(c.data()[i]) - exact.data()[i]);
      const double bound =
          (2 * kBf16Unit + kBf16Unit * kBf16Unit + (double(t.k) + 3) * kFp32Unit) * scale.data()[i];
      ASSERT_LE(error, bound) << "m " << t.m << " n " << t.n << " k " << t.k << " element " << i;
      worst = std::max(worst, error / scale.data()[i]);
    }
    // and it is bf16, not fp32: some element is off by ten times fp32's own bound
    EXPECT_GT(worst, 10 * (double(t.k) + 3) * kFp32Unit) << "m " << t.m << " n " << t.n;
  }
}

TEST(Bf16Products, GiveTheSameBitsRunToRunAndOnAnotherThread) {
  if (!bf16_products_available()) GTEST_SKIP() << "no bf16 products on this machine";
  RandomStream rng(5);
  const Matrix<float> a = random_matrix(rng, 256, 256), b = random_matrix(rng, 256, 128);
  Matrix<float> first(256, 128), again(256, 128), elsewhere(256, 128);
  gemm<float>(Op::none, Op::none, 1.0f, a, b, 0.0f, first, Precision::bf16);
  gemm<float>(Op::none, Op::none, 1.0f, a, b, 0.0f, again, Precision::bf16);
  std::thread([&] {
    gemm<float>(Op::none, Op::none, 1.0f, a, b, 0.0f, elsewhere, Precision::bf16);
  }).join();
  EXPECT_EQ(first, again);
  EXPECT_EQ(first, elsewhere);
}

double relative(const Matrix<float>& x, const Matrix<float>& reference) {
  return double((x - reference).norm() / reference.norm());
}

TEST(Bf16Products, ANetworksOutputAndGradientsFollowFp32) {
  if (!bf16_products_available()) GTEST_SKIP() << "no bf16 products on this machine";
  // one network's parameters run through an fp32 and a bf16 copy of the same layout
  Parameters<float> params, params_bf16;
  const Mlp<float> fp32(params, "q", MlpShape{39, {256, 256}, 1, true});
  const Mlp<float> half(params_bf16, "q",
                        MlpShape{39, {256, 256}, 1, true, Activation::tanh, Precision::bf16});
  RandomStream init(6), rng(7);
  fp32.initialize(params, init);
  params_bf16.copy_values_from(params);
  const Matrix<float> x = random_matrix(rng, 39, 128), d_out = random_matrix(rng, 1, 128);
  MlpTape<float> tape, tape_bf16;
  Matrix<float> dx, dx_bf16;
  fp32.forward(params, x, tape);
  half.forward(params_bf16, x, tape_bf16);
  params.zero_grad();
  params_bf16.zero_grad();
  fp32.backward(params, tape, d_out, &dx, &params.grads());
  half.backward(params_bf16, tape_bf16, d_out, &dx_bf16, &params_bf16.grads());
  // three products on every path forward and three back, each off by at most 2u relative in its
  // terms (u = 2^-8): about 2.3% at worst, far less where the errors' signs mix; well above
  // fp32's 1e-6
  const double output = relative(tape_bf16.output, tape.output);
  const double input_gradient = relative(dx_bf16, dx);
  const Eigen::Map<const Matrix<float>> g(params.grads().data(), Eigen::Index(params.size()), 1);
  const Eigen::Map<const Matrix<float>> g16(params_bf16.grads().data(),
                                            Eigen::Index(params_bf16.size()), 1);
  const double gradient = relative(g16, g);
  EXPECT_LT(output, 6 * 2 * kBf16Unit) << output;
  EXPECT_LT(input_gradient, 6 * 2 * kBf16Unit) << input_gradient;
  EXPECT_LT(gradient, 6 * 2 * kBf16Unit) << gradient;
  EXPECT_GT(gradient, 1e-5) << "the bf16 network ran in fp32";
  std::printf("relative differences: output %.2e, input gradient %.2e, parameter gradient %.2e\n",
              output, input_gradient, gradient);
}

TEST(Bf16Products, AreRefusedWithTheReasonWhereTheyCannotRun) {
  ::setenv("OHPRL_BF16", "off", 1);
  EXPECT_FALSE(bf16_products_available());
  try {
    require_bf16_products("precision");
    ADD_FAILURE() << "bf16 was not refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("precision: bf16 is switched off"), std::string::npos)
        << e.what();
  }
  ::unsetenv("OHPRL_BF16");
  if (bf16_products_available()) {
    EXPECT_NO_THROW(require_bf16_products("precision"));
  }
  // double precision has no bf16 path, and says so rather than running fp64
  Eigen::MatrixXd a = Eigen::MatrixXd::Ones(4, 4), c(4, 4);
  EXPECT_THROW(gemm<double>(Op::none, Op::none, 1.0, a, a, 0.0, c, Precision::bf16),
               std::logic_error);
}

}  // namespace
}  // namespace ohprl::nn
