// gemm() against Eigen's own product on every path it takes: general products, one-column and
// one-row products (gemv), an empty inner dimension, transposes, strided blocks, accumulation.
#include "engine/nn/gemm.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace ohprl::nn {
namespace {

using Mat = Eigen::MatrixXd;

Mat apply(Op op, const Mat& m) {
  return op == Op::none ? m : Mat(m.transpose());
}

TEST(Gemm, MatchesEigenOnEveryShapeAndTranspose) {
  const Eigen::Index sizes[][3] = {{5, 4, 3}, {1, 4, 3}, {5, 1, 3},
                                   {1, 1, 3}, {5, 4, 1}, {2, 3, 7}};
  for (const auto& mnk : sizes) {
    const Eigen::Index m = mnk[0], n = mnk[1], k = mnk[2];
    for (Op op_a : {Op::none, Op::transpose}) {
      for (Op op_b : {Op::none, Op::transpose}) {
        const Mat a = op_a == Op::none ? Mat::Random(m, k) : Mat::Random(k, m);
        const Mat b = op_b == Op::none ? Mat::Random(k, n) : Mat::Random(n, k);
        const Mat c0 = Mat::Random(m, n);
        Mat c = c0;
        gemm<double>(op_a, op_b, 0.5, a, b, 2.0, c);
        const Mat expected = 0.5 * apply(op_a, a) * apply(op_b, b) + 2.0 * c0;
        EXPECT_LT((c - expected).cwiseAbs().maxCoeff(), 1e-12)
            << m << "x" << n << "x" << k << " ops " << int(op_a) << int(op_b);
        Mat fresh = Mat::Constant(m, n, 1e300);  // beta 0 ignores what is there
        gemm<double>(op_a, op_b, 1.0, a, b, 0.0, fresh);
        EXPECT_LT((fresh - apply(op_a, a) * apply(op_b, b)).cwiseAbs().maxCoeff(), 1e-12);
      }
    }
  }
}

TEST(Gemm, WorksOnStridedBlocksAndAnEmptyInnerDimension) {
  const Mat big_a = Mat::Random(9, 8), big_b = Mat::Random(7, 6);
  Mat big_c = Mat::Zero(10, 10);
  const auto a = big_a.block(1, 2, 4, 3);  // outer stride 9
  const auto b = big_b.block(2, 1, 3, 5);  // outer stride 7
  auto c = big_c.block(3, 3, 4, 5);
  gemm<double>(Op::none, Op::none, 1.0, a, b, 0.0, c);
  EXPECT_LT((big_c.block(3, 3, 4, 5) - Mat(a) * Mat(b)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(big_c.topRows(3).cwiseAbs().maxCoeff(), 0.0) << "wrote outside its block";
  // a one-column block of a wider matrix
  auto column = big_c.block(0, 9, 4, 1);
  gemm<double>(Op::none, Op::none, 1.0, a, big_b.block(0, 0, 3, 1), 0.0, column);
  EXPECT_LT(
      (Mat(big_c.block(0, 9, 4, 1)) - Mat(a) * Mat(big_b.block(0, 0, 3, 1))).cwiseAbs().maxCoeff(),
      1e-12);

  Mat c2 = Mat::Constant(3, 2, 4.0);
  gemm<double>(Op::none, Op::none, 1.0, Mat(3, 0), Mat(0, 2), 0.5, c2);
  EXPECT_EQ(c2, Mat::Constant(3, 2, 2.0));
}

TEST(Gemm, RefusesShapesThatDoNotAgree) {
  Mat c(2, 2);
  EXPECT_THROW(gemm<double>(Op::none, Op::none, 1.0, Mat(2, 3), Mat(4, 2), 0.0, c),
               std::invalid_argument);
  EXPECT_THROW(gemm<double>(Op::none, Op::none, 1.0, Mat(2, 3), Mat(3, 3), 0.0, c),
               std::invalid_argument);
}

TEST(GemmRecorder, RecordsEveryProductOnItsThreadAndReplaysThem) {
  Mat c(4, 5);
  std::vector<GemmShape> shapes;
  {
    GemmRecorder recorder;
    gemm<double>(Op::none, Op::none, 1.0, Mat::Random(4, 3), Mat::Random(3, 5), 0.0, c);
    gemm<double>(Op::transpose, Op::none, 1.0, Mat::Random(3, 4), Mat::Random(3, 5), 0.0, c);
    shapes = recorder.shapes();
  }
  gemm<double>(Op::none, Op::none, 1.0, Mat::Random(4, 3), Mat::Random(3, 5), 0.0, c);
  ASSERT_EQ(shapes.size(), 2u);
  EXPECT_EQ(shapes[1].op_a, Op::transpose);
  EXPECT_EQ(shapes[1].m, 4);
  EXPECT_EQ(shapes[1].n, 5);
  EXPECT_EQ(shapes[1].k, 3);
  GemmReplay replay(shapes);
  EXPECT_DOUBLE_EQ(replay.flops(), 2 * 2.0 * 4 * 5 * 3);
  replay.run();
}

}  // namespace
}  // namespace ohprl::nn
