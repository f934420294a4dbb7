#include "engine/plot/field_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/core/atomic_file.h"
#include "engine/core/errors.h"
#include "engine/plot/line_plot.h"

namespace ohprl {
namespace {

const cv::Scalar kInk(40, 40, 40);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

void text(cv::Mat& image, const std::string& s, cv::Point at, double scale = 0.45,
          const cv::Scalar& colour = kInk) {
  cv::putText(image, s, at, kFont, scale, colour, 1, cv::LINE_AA);
}

int text_width(const std::string& s, double scale = 0.45) {
  int baseline = 0;
  return cv::getTextSize(s, kFont, scale, 1, &baseline).width;
}

std::string label_of(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g", v);
  return buffer;
}

// 0..1 to a viridis colour (OpenCV's colour map, one lookup)
cv::Vec3b colour_of(double unit) {
  static const cv::Mat lut = [] {
    cv::Mat ramp(1, 256, CV_8UC1);
    for (int i = 0; i < 256; ++i) ramp.at<unsigned char>(0, i) = static_cast<unsigned char>(i);
    cv::Mat out;
    cv::applyColorMap(ramp, out, cv::COLORMAP_VIRIDIS);
    return out;
  }();
  const int i = static_cast<int>(std::lround(std::clamp(unit, 0.0, 1.0) * 255.0));
  return lut.at<cv::Vec3b>(0, i);
}

}  // namespace

void write_field_plot(const std::string& path, const FieldSpec& spec,
                      const std::vector<std::vector<double>>& values,
                      const std::vector<FieldRect>& outlines) {
  if (values.empty() || values.front().empty())
    throw RuntimeError("field plot " + path + ": no values");
  const auto rows = static_cast<int>(values.size());
  const auto cols = static_cast<int>(values.front().size());
  for (const auto& row : values) {
    if (static_cast<int>(row.size()) != cols)
      throw RuntimeError("field plot " + path + ": ragged grid");
  }
  const int cell = std::max(1, spec.cell_pixels);
  const int left = 70, top = 60, field_w = cols * cell, field_h = rows * cell;
  const int bar_left = left + field_w + 30, bar_w = 18;
  const int width = bar_left + bar_w + 70, height = top + field_h + 50;
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(255, 255, 255));

  const double span = spec.value_hi > spec.value_lo ? spec.value_hi - spec.value_lo : 1.0;
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double v = values[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
      const cv::Vec3b colour =
          std::isfinite(v) ? colour_of((v - spec.value_lo) / span) : cv::Vec3b(200, 200, 200);
      const int y0 = top + field_h - (r + 1) * cell;  // row 0 at the bottom
      cv::rectangle(image, cv::Rect(left + c * cell, y0, cell, cell),
                    cv::Scalar(colour[0], colour[1], colour[2]), cv::FILLED);
    }
  }
  const auto px = [&](double x) {
    return left +
           static_cast<int>(std::lround((x - spec.x_lo) / (spec.x_hi - spec.x_lo) * field_w));
  };
  const auto py = [&](double y) {
    return top + field_h -
           static_cast<int>(std::lround((y - spec.y_lo) / (spec.y_hi - spec.y_lo) * field_h));
  };
  for (const FieldRect& o : outlines) {
    cv::rectangle(image, {px(o.x_lo), py(o.y_hi)}, {px(o.x_hi), py(o.y_lo)},
                  cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
    text(image, o.label, {px(o.x_lo) + 3, py(o.y_hi) - 5}, 0.42, cv::Scalar(255, 255, 255));
  }
  cv::rectangle(image, {left, top}, {left + field_w, top + field_h}, kInk, 1);
  for (double t : nice_ticks(spec.x_lo, spec.x_hi)) {
    const std::string s = label_of(t);
    cv::line(image, {px(t), top + field_h}, {px(t), top + field_h + 4}, kInk, 1);
    text(image, s, {px(t) - text_width(s) / 2, top + field_h + 18});
  }
  for (double t : nice_ticks(spec.y_lo, spec.y_hi)) {
    const std::string s = label_of(t);
    cv::line(image, {left - 4, py(t)}, {left, py(t)}, kInk, 1);
    text(image, s, {left - 8 - text_width(s), py(t) + 5});
  }
  text(image, spec.title, {left, 24}, 0.6);
  text(image, spec.y_label, {left, top - 8});
  text(image, spec.x_label, {left + field_w / 2 - text_width(spec.x_label) / 2, height - 12});

  // the colour bar, value_lo at the bottom
  for (int y = 0; y < field_h; ++y) {
    const cv::Vec3b colour = colour_of(1.0 - static_cast<double>(y) / std::max(1, field_h - 1));
    cv::line(image, {bar_left, top + y}, {bar_left + bar_w, top + y},
             cv::Scalar(colour[0], colour[1], colour[2]), 1);
  }
  cv::rectangle(image, {bar_left, top}, {bar_left + bar_w, top + field_h}, kInk, 1);
  for (double t : nice_ticks(spec.value_lo, spec.value_hi, 5)) {
    const int y =
        top + field_h - static_cast<int>(std::lround((t - spec.value_lo) / span * field_h));
    cv::line(image, {bar_left + bar_w, y}, {bar_left + bar_w + 4, y}, kInk, 1);
    text(image, label_of(t), {bar_left + bar_w + 7, y + 5});
  }
  text(image, spec.value_label, {bar_left, top - 8});

  std::vector<unsigned char> png;
  if (!cv::imencode(".png", image, png)) throw RuntimeError("cannot encode the plot " + path);
  write_file_atomically(path, std::string(png.begin(), png.end()));
}

}  // namespace ohprl
