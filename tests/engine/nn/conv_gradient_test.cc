// The image layers (issue 19) against independent references: the convolution against a direct
// six-loop convolution, and its backward pass, spatial softmax's forward and backward, against
// central finite differences (double precision, relative error under 1e-6), with padding,
// stride, several channels and a batch.
#include <gtest/gtest.h>

#include "engine/core/random.h"
#include "engine/nn/conv2d.h"
#include "engine/nn/spatial_softmax.h"
#include "tests/engine/nn/gradient_check.h"

namespace ohprl::nn::testing {
namespace {

// out[f, oy, ox] = b[f] + sum_{c,ky,kx} w[f, (c*k+ky)*k+kx] * in[c, oy*s-p+ky, ox*s-p+kx]
Matrix<double> direct_convolution(const Conv2dShape& s, const Matrix<double>& w,
                                  const Matrix<double>& bias, const Matrix<double>& x) {
  Matrix<double> out(s.outputs(), x.cols());
  const Eigen::Index ho = s.out_height(), wo = s.out_width(), k = s.kernel;
  for (Eigen::Index b = 0; b < x.cols(); ++b) {
    for (Eigen::Index f = 0; f < s.filters; ++f) {
      for (Eigen::Index oy = 0; oy < ho; ++oy) {
        for (Eigen::Index ox = 0; ox < wo; ++ox) {
          double sum = bias(f, 0);
          for (Eigen::Index c = 0; c < s.channels; ++c) {
            for (Eigen::Index ky = 0; ky < k; ++ky) {
              for (Eigen::Index kx = 0; kx < k; ++kx) {
                const Eigen::Index y = oy * s.stride - s.padding + ky;
                const Eigen::Index xx = ox * s.stride - s.padding + kx;
                if (y < 0 || y >= s.height || xx < 0 || xx >= s.width) continue;
                sum += w(f, (c * k + ky) * k + kx) * x((c * s.height + y) * s.width + xx, b);
              }
            }
          }
          out((f * ho + oy) * wo + ox, b) = s.relu ? std::max(sum, 0.0) : sum;
        }
      }
    }
  }
  return out;
}

struct ConvCase {
  const char* name;
  Conv2dShape shape;
};

class ConvGradient : public ::testing::TestWithParam<ConvCase> {};

TEST_P(ConvGradient, ForwardIsTheDirectConvolutionAndBackwardMatchesFiniteDifferences) {
  const Conv2dShape s = GetParam().shape;
  RandomStream rng(5);
  Parameters<double> params;
  const Conv2d<double> conv(params, "c", s);
  conv.initialize(params, rng);
  for (double& v : params.values()) v += rng.uniform(-0.1, 0.1);  // biases too
  Matrix<double> x = random_matrix(rng, s.inputs(), 3);
  Conv2dTape<double> tape;
  conv.forward(params, x, tape);
  const Matrix<double> reference = direct_convolution(s, params.value(0), params.value(1), x);
  ASSERT_EQ(tape.output.rows(), reference.rows());
  EXPECT_LT((tape.output - reference).cwiseAbs().maxCoeff(), 1e-12);

  const Matrix<double> w = random_matrix(rng, s.outputs(), 3);
  auto loss = [&] {
    Conv2dTape<double> t;
    conv.forward(params, x, t);
    return (t.output.array() * w.array()).sum();
  };
  params.zero_grad();
  Matrix<double> dx;
  conv.backward(params, tape, w, &dx, &params.grads());
  expect_gradient(params.values(), params.grads(), loss, std::string(GetParam().name) + "_params");
  std::vector<double> xs = flatten(x);
  const std::vector<double> dxs = flatten(dx);
  expect_gradient(
      xs, dxs,
      [&] {
        x = Eigen::Map<const Matrix<double>>(xs.data(), x.rows(), x.cols());
        return loss();
      },
      std::string(GetParam().name) + "_input");
}

INSTANTIATE_TEST_SUITE_P(Shapes, ConvGradient,
                         ::testing::Values(ConvCase{"same_padding", {2, 5, 6, 3, 3, 1, 1, true}},
                                           ConvCase{"stride_two", {3, 7, 7, 2, 3, 2, 0, false}},
                                           ConvCase{"wide_kernel_padded",
                                                    {1, 6, 5, 4, 5, 2, 2, true}},
                                           ConvCase{"pointwise", {4, 3, 3, 2, 1, 1, 0, false}}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Conv2d, RefusesAKernelThatDoesNotFitAndAnInputOfAnotherSize) {
  Parameters<double> params;
  EXPECT_THROW(Conv2d<double>(params, "c", Conv2dShape{1, 2, 2, 1, 5, 1, 0, true}),
               std::invalid_argument);
  const Conv2d<double> conv(params, "d", Conv2dShape{1, 4, 4, 1, 3, 1, 1, true});
  Conv2dTape<double> tape;
  EXPECT_THROW(conv.forward(params, Matrix<double>::Zero(15, 1), tape), std::invalid_argument);
}

TEST(Conv2d, SinglePrecisionAgreesWithTheDirectConvolution) {
  const Conv2dShape s{3, 12, 10, 8, 3, 2, 1, true};
  RandomStream rng(3);
  Parameters<float> params;
  const Conv2d<float> conv(params, "c", s);
  conv.initialize(params, rng);
  const Matrix<double> x = random_matrix(rng, s.inputs(), 4);
  Conv2dTape<float> tape;
  conv.forward(params, x.cast<float>(), tape);
  const Matrix<double> reference =
      direct_convolution(s, params.value(0).cast<double>(), params.value(1).cast<double>(), x);
  EXPECT_LT((tape.output.cast<double>() - reference).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(SpatialSoftmax, ExpectedCoordinatesAndGradientMatchFiniteDifferences) {
  RandomStream rng(9);
  const SpatialSoftmax<double> head(3, 4, 5, 0.7);
  Matrix<double> x = random_matrix(rng, head.inputs(), 2, 2.0);
  // a channel peaked at one pixel reports that pixel's coordinates
  x.col(0).segment(0, 20).setConstant(-50);
  x(0 * 20 + 2 * 5 + 4, 0) = 50;  // y = 2 of 0..3, x = 4 of 0..4
  SpatialSoftmaxTape<double> tape;
  head.forward(x, tape);
  EXPECT_NEAR(tape.output(0, 0), 1.0, 1e-9);        // x: the right edge
  EXPECT_NEAR(tape.output(1, 0), 1.0 / 3.0, 1e-9);  // y: -1 + 2 * 2/3
  const Matrix<double> w = random_matrix(rng, head.outputs(), 2);
  Matrix<double> dx;
  head.backward(tape, w, dx);
  std::vector<double> xs = flatten(x);
  expect_gradient(
      xs, flatten(dx),
      [&] {
        SpatialSoftmaxTape<double> t;
        head.forward(Eigen::Map<const Matrix<double>>(xs.data(), x.rows(), x.cols()), t);
        return (t.output.array() * w.array()).sum();
      },
      "spatial_softmax_input");
}

}  // namespace
}  // namespace ohprl::nn::testing
