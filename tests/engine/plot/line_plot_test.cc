#include "engine/plot/line_plot.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <set>
#include <tuple>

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

TEST(LinePlot, TenSeriesGetTenColours) {
  // an experiment's curves: nine methods must not share a colour
  const std::string path = "/tmp/ohprl-plot-colours-" + std::to_string(::getpid()) + ".png";
  std::vector<PlotSeries> series;
  for (int k = 0; k < 10; ++k) {
    series.push_back({"series " + std::to_string(k), {0, 1}, {0.1 * k, 0.1 * k}});
  }
  write_line_plot(path, {"Colours", "x", "y", 0.0, 1.0, 640, 400}, series);
  const cv::Mat image = cv::imread(path);
  ASSERT_FALSE(image.empty());
  // the saturated colours of the picture (not white, grey ink or grid): one per series
  std::set<std::tuple<int, int, int>> colours;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
      colours.insert({p[0], p[1], p[2]});
    }
  }
  int palette_colours = 0;
  for (const auto& bgr : {std::tuple{180, 119, 31},
                          {14, 127, 255},
                          {44, 160, 44},
                          {40, 39, 214},
                          {189, 103, 148},
                          {75, 86, 140},
                          {194, 119, 227},
                          {127, 127, 127},
                          {34, 189, 188},
                          {207, 190, 23}}) {
    palette_colours += colours.count(bgr) > 0 ? 1 : 0;
  }
  EXPECT_EQ(palette_colours, 10);
  std::remove(path.c_str());
}

// pixels of the first palette colour at 20% over white (the band's tint) between 25% and 40%
// of the way up the plot (400 high, its frame 50 px in from top and bottom), clear of the line
int band_pixels(const cv::Mat& image) {
  int n = 0;
  for (int y = 350 - static_cast<int>(0.4 * 300); y < 350 - static_cast<int>(0.25 * 300); ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b p = image.at<cv::Vec3b>(y, x);
      if (std::abs(p[0] - 240) <= 2 && std::abs(p[1] - 228) <= 2 && std::abs(p[2] - 210) <= 2) ++n;
    }
  }
  return n;
}

TEST(LinePlot, ABandShadesBetweenItsLowAndHighUnderTheLine) {
  const std::string path = "/tmp/ohprl-plot-band-" + std::to_string(::getpid()) + ".png";
  const PlotSpec spec{"Band", "x", "y", 0.0, 1.0, 640, 400};
  const PlotSeries s{"mean", {0, 1, 2, 3}, {0.5, 0.5, 0.5, 0.5}};
  write_line_plot(path, spec, {s}, {PlotBand{{0.2, 0.2, 0.2, 0.2}, {0.8, 0.8, 0.8, 0.8}}});
  const cv::Mat banded = cv::imread(path);
  write_line_plot(path, spec, {s});
  const cv::Mat plain = cv::imread(path);
  std::remove(path.c_str());
  ASSERT_FALSE(banded.empty());
  EXPECT_EQ(band_pixels(plain), 0);
  // that strip is shaded over (nearly) the plot's whole width, 550 px
  EXPECT_GT(band_pixels(banded), 0.9 * 550 * 45);
  // a quarter of the way up the plot is inside the band, a tenth of the way is not
  const int x = 320, bottom = 400 - 50, top = 50;
  const auto at = [&](double fraction) {
    return banded.at<cv::Vec3b>(bottom - static_cast<int>(fraction * (bottom - top)), x);
  };
  EXPECT_NEAR(at(0.3)[0], 240, 2);
  EXPECT_EQ(at(0.1)[0], 255);
}

int pixels_of(const cv::Mat& image, cv::Vec3b bgr, int x_from, int x_to) {
  int n = 0;
  for (int y = 0; y < image.rows; ++y) {
    for (int x = x_from; x < x_to; ++x) n += image.at<cv::Vec3b>(y, x) == bgr ? 1 : 0;
  }
  return n;
}

TEST(LinePlot, ALegendOfManySeriesStandsBesideTheFrameWhichKeepsItsHeight) {
  const std::string path = "/tmp/ohprl-plot-legend-" + std::to_string(::getpid()) + ".png";
  std::vector<PlotSeries> series;
  for (int k = 0; k < 12; ++k) {
    series.push_back({"method " + std::to_string(k), {0, 1}, {0.05 + 0.08 * k, 0.05 + 0.08 * k}});
  }
  series[0].y = {0.97, 0.97};  // by the frame's top edge, where a legend above would crowd
  write_line_plot(path, {"Legend", "x", "y", 0.0, 1.0, 800, 400}, series);
  const cv::Mat image = cv::imread(path);
  std::remove(path.c_str());
  ASSERT_FALSE(image.empty());
  // the frame's top border is at 50 px whatever the series' count (it used to move down 16 px
  // per series beyond two); find the frame's right border on that row
  int right = -1;
  for (int x = image.cols - 1; x > 0; --x) {
    const cv::Vec3b p = image.at<cv::Vec3b>(200, x);
    if (p == cv::Vec3b(40, 40, 40)) {
      right = x;
      break;
    }
  }
  ASSERT_GT(right, 300);
  int top = 0;  // the frame's left border, from the top down
  while (top < image.rows && image.at<cv::Vec3b>(top, 70) != cv::Vec3b(40, 40, 40)) ++top;
  EXPECT_EQ(top, 50) << "the frame's top moved";
  const cv::Vec3b first(180, 119, 31);
  // series 0's swatch lies right of the frame, and its line runs along the whole frame width
  EXPECT_GT(pixels_of(image, first, right + 1, image.cols), 10);
  EXPECT_GT(pixels_of(image, first, 70, right), 0.9 * (right - 70));
}

TEST(LinePlot, ASeriesKeepsTheColourItAsksForAndItsDash) {
  const std::string path = "/tmp/ohprl-plot-dash-" + std::to_string(::getpid()) + ".png";
  const cv::Vec3b third(44, 160, 44);  // palette colour 2
  const auto drawn = [&](int dash) {
    write_line_plot(path, {"Dash", "x", "y", 0.0, 1.0, 640, 400},
                    {{"a", {0, 1}, {0.5, 0.5}, 2, dash}});
    const cv::Mat image = cv::imread(path);
    return pixels_of(image, third, 70, 620);
  };
  const int solid = drawn(0), dashed = drawn(1), dotted = drawn(2);
  std::remove(path.c_str());
  EXPECT_GT(solid, 500);  // colour 2 although the series is the first
  EXPECT_LT(dashed, 0.8 * solid);
  EXPECT_GT(dashed, 0.4 * solid);
  EXPECT_LT(dotted, dashed);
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
