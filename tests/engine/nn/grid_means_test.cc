// Grid means: each cell's mean against a loop over its pixels for grids that divide the maps and
// ones that do not (every pixel in exactly one cell), backward against finite differences, and
// grids that do not fit refused.
#include "engine/nn/grid_means.h"

#include <gtest/gtest.h>

#include <vector>

#include "engine/core/random.h"

namespace ohprl::testing {
namespace {

TEST(GridMeans, EachCellIsTheMeanOfItsPixelsAndTheCellsCoverTheMapOnce) {
  const Eigen::Index channels = 3, height = 7, width = 5;
  nn::Matrix<double> maps(channels * height * width, 2);
  RandomStream rng(3);
  for (Eigen::Index k = 0; k < maps.size(); ++k) maps.data()[k] = rng.uniform(-2, 2);
  for (Eigen::Index grid : {1, 2, 3, 5}) {
    const nn::GridMeans<double> means(channels, height, width, grid);
    ASSERT_EQ(means.outputs(), channels * grid * grid);
    for (Eigen::Index b = 0; b < 2; ++b) {
      std::vector<double> out(static_cast<std::size_t>(means.outputs()));
      means.forward(maps, b, out.data());
      std::vector<int> covered(static_cast<std::size_t>(channels * height * width), 0);
      for (Eigen::Index c = 0; c < channels; ++c) {
        for (Eigen::Index gy = 0; gy < grid; ++gy) {
          for (Eigen::Index gx = 0; gx < grid; ++gx) {
            double sum = 0;
            int pixels = 0;
            for (Eigen::Index y = 0; y < height; ++y) {
              for (Eigen::Index x = 0; x < width; ++x) {
                // pixel (y, x) is in the cell whose edges floor(k * size / grid) bracket it
                if (!(y >= gy * height / grid && y < (gy + 1) * height / grid)) continue;
                if (!(x >= gx * width / grid && x < (gx + 1) * width / grid)) continue;
                sum += maps((c * height + y) * width + x, b);
                ++pixels;
                ++covered[static_cast<std::size_t>((c * height + y) * width + x)];
              }
            }
            ASSERT_GT(pixels, 0);
            EXPECT_NEAR(out[static_cast<std::size_t>((c * grid + gy) * grid + gx)], sum / pixels,
                        1e-12)
                << "grid " << grid << " cell " << c << "," << gy << "," << gx;
          }
        }
      }
      for (int n : covered) EXPECT_EQ(n, 1) << "grid " << grid;
    }
  }
}

TEST(GridMeans, BackwardMatchesFiniteDifferencesAndAdds) {
  const Eigen::Index channels = 2, height = 6, width = 5, grid = 4;
  const nn::GridMeans<double> means(channels, height, width, grid);
  nn::Matrix<double> maps(means.inputs(), 1);
  RandomStream rng(5);
  for (Eigen::Index k = 0; k < maps.size(); ++k) maps.data()[k] = rng.uniform(-1, 1);
  std::vector<double> weights(static_cast<std::size_t>(means.outputs()));
  for (double& w : weights) w = rng.uniform(-1, 1);
  const auto loss = [&] {
    std::vector<double> out(weights.size());
    means.forward(maps, 0, out.data());
    double sum = 0;
    for (std::size_t k = 0; k < out.size(); ++k) sum += weights[k] * out[k];
    return sum;
  };
  nn::Matrix<double> d(means.inputs(), 1);
  d.setConstant(0.5);  // backward adds to what is there
  means.backward(weights.data(), d, 0);
  for (Eigen::Index i = 0; i < maps.rows(); ++i) {
    const double saved = maps(i, 0), h = 1e-4;
    maps(i, 0) = saved + h;
    const double up = loss();
    maps(i, 0) = saved - h;
    const double down = loss();
    maps(i, 0) = saved;
    EXPECT_NEAR(d(i, 0) - 0.5, (up - down) / (2 * h), 1e-9) << "pixel " << i;
  }
}

TEST(GridMeans, AGridThatDoesNotFitIsRefused) {
  EXPECT_THROW(nn::GridMeans<float>(4, 6, 5, 0), std::invalid_argument);
  EXPECT_THROW(nn::GridMeans<float>(4, 6, 5, 6), std::invalid_argument);  // wider than 5
  EXPECT_NO_THROW(nn::GridMeans<float>(4, 6, 5, 5));
}

}  // namespace
}  // namespace ohprl::testing
