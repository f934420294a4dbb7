#include "engine/plot/field_plot.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include "engine/core/errors.h"

namespace ohprl {
namespace {

TEST(FieldPlot, LowAndHighValuesGetTheEndsOfTheColourMapWhereTheyLie) {
  const std::string path = "/tmp/ohprl-field-test-" + std::to_string(::getpid()) + ".png";
  // 10 x 20 cells: the left half 0, the right half 1
  std::vector<std::vector<double>> values(10, std::vector<double>(20, 0.0));
  for (auto& row : values) std::fill(row.begin() + 10, row.end(), 1.0);
  FieldSpec spec;
  spec.title = "beta";
  spec.cell_pixels = 5;
  write_field_plot(path, spec, values);
  const cv::Mat image = cv::imread(path);
  ASSERT_FALSE(image.empty());
  // the field starts at (70, 60); cells are 5 px: sample the middle of a left and a right cell
  const cv::Vec3b low = image.at<cv::Vec3b>(60 + 25, 70 + 12);
  const cv::Vec3b high = image.at<cv::Vec3b>(60 + 25, 70 + 87);
  // viridis: dark purple at 0 (blue > red > green in BGR), yellow at 1 (green and red high)
  EXPECT_GT(low[0], low[1]);
  EXPECT_LT(low[1], 60);
  EXPECT_GT(high[1], 180);
  EXPECT_GT(high[2], 180);
  EXPECT_LT(high[0], 100);
  std::remove(path.c_str());
}

TEST(FieldPlot, AnEmptyOrRaggedGridIsRefused) {
  EXPECT_THROW(write_field_plot("/tmp/ohprl-never.png", {}, {}), RuntimeError);
  EXPECT_THROW(write_field_plot("/tmp/ohprl-never.png", {}, {{0.0, 1.0}, {0.5}}), RuntimeError);
}

}  // namespace
}  // namespace ohprl
