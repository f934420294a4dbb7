#include "engine/plot/line_plot.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

namespace ohprl {
namespace {

TEST(NiceTicks, UseOneTwoOrFiveTimesAPowerOfTen) {
  EXPECT_EQ(nice_ticks(0, 1, 6), (std::vector<double>{0, 0.2, 0.4, 0.6000000000000001, 0.8, 1}));
  const auto ticks = nice_ticks(0, 3900, 6);
  ASSERT_GE(ticks.size(), 4u);
  EXPECT_DOUBLE_EQ(ticks[1] - ticks[0], 1000.0);
  EXPECT_EQ(nice_ticks(5, 5), std::vector<double>{5});
}

TEST(LinePlot, WritesAPngOfTheRequestedSizeWithTheSeriesDrawn) {
  const std::string path = "/tmp/ohprl-plot-test-" + std::to_string(::getpid()) + ".png";
  PlotSeries s{"rate", {0, 1, 2, 3}, {0, 0.5, 0.75, 1.0}};
  write_line_plot(path, {"Success", "tick", "rate", 0.0, 1.0, 640, 400}, {s});
  const cv::Mat image = cv::imread(path);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 640);
  EXPECT_EQ(image.rows, 400);
  // the first palette colour (BGR 180,119,31) appears: the line was drawn
  int coloured = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
      if (p[0] == 180 && p[1] == 119 && p[2] == 31) ++coloured;
    }
  }
  EXPECT_GT(coloured, 100);
  std::remove(path.c_str());
}

TEST(LinePlot, EmptySeriesStillGiveAnImage) {
  const std::string path = "/tmp/ohprl-plot-empty-" + std::to_string(::getpid()) + ".png";
  PlotSpec spec;
  spec.title = "Nothing yet";
  write_line_plot(path, spec, {{"none", {}, {}}});
  EXPECT_FALSE(cv::imread(path).empty());
  std::remove(path.c_str());
}

}  // namespace
}  // namespace ohprl
