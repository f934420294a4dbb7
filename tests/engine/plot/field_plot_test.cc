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

TEST(FieldPlot, RowZeroIsAtTheBottom) {
  const std::string path = "/tmp/ohprl-field-rows-" + std::to_string(::getpid()) + ".png";
  // rows 0..4 (low y) at 1, rows 5..9 at 0
  std::vector<std::vector<double>> values(10, std::vector<double>(10, 0.0));
  for (int r = 0; r < 5; ++r) values[static_cast<std::size_t>(r)].assign(10, 1.0);
  FieldSpec spec;
  spec.cell_pixels = 5;
  write_field_plot(path, spec, values);
  const cv::Mat image = cv::imread(path);
  ASSERT_FALSE(image.empty());
  const cv::Vec3b top = image.at<cv::Vec3b>(60 + 2, 70 + 25);      // the field's first pixel row
  const cv::Vec3b bottom = image.at<cv::Vec3b>(60 + 47, 70 + 25);  // its last cell row
  EXPECT_LT(top[1], 60);      // dark: the value 0 of the high rows
  EXPECT_GT(bottom[1], 180);  // yellow: the value 1 of row 0
  std::remove(path.c_str());
}

TEST(FieldPlot, AnEmptyOrRaggedGridIsRefused) {
  EXPECT_THROW(write_field_plot("/tmp/ohprl-never.png", {}, {}), RuntimeError);
  EXPECT_THROW(write_field_plot("/tmp/ohprl-never.png", {}, {{0.0, 1.0}, {0.5}}), RuntimeError);
}

}  // namespace
}  // namespace ohprl
