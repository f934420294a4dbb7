#include "engine/plot/line_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "engine/core/atomic_file.h"
#include "engine/core/errors.h"

namespace ohprl {
namespace {

// matplotlib's tab10 in BGR: ten series (an experiment's nine methods) get ten colours
const cv::Scalar kPalette[] = {{180, 119, 31},  {14, 127, 255}, {44, 160, 44},   {40, 39, 214},
                               {189, 103, 148}, {75, 86, 140},  {194, 119, 227}, {127, 127, 127},
                               {34, 189, 188},  {207, 190, 23}};
const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kGrid(225, 225, 225);
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

std::string tick_label(double value, double step) {
  char buffer[32];
  if (std::abs(value) >= 1e5 || (step < 1e-3 && value != 0)) {
    std::snprintf(buffer, sizeof buffer, "%.3g", value);
  } else {
    const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step)));
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  }
  return buffer;
}

void text(cv::Mat& image, const std::string& s, cv::Point at, double scale = 0.45,
          int thickness = 1) {
  cv::putText(image, s, at, kFont, scale, kInk, thickness, cv::LINE_AA);
}

int text_width(const std::string& s, double scale = 0.45) {
  int baseline = 0;
  return cv::getTextSize(s, kFont, scale, 1, &baseline).width;
}

cv::Scalar colour_of(const std::vector<PlotSeries>& series, std::size_t k) {
  const int index = series[k].colour >= 0 ? series[k].colour : static_cast<int>(k);
  return kPalette[index % kPlotColours];
}

// a polyline drawn in on/off pieces along its length: dashed (1), dotted (2), dash-dot (3),
// long dashes (4)
void draw_line(cv::Mat& image, const std::vector<cv::Point>& points, const cv::Scalar& colour,
               int dash) {
  if (dash <= 0) {
    cv::polylines(image, points, false, colour, 2, cv::LINE_AA);
    return;
  }
  static const std::vector<double> patterns[] = {{10, 6}, {2, 5}, {10, 5, 2, 5}, {20, 5}};
  const std::vector<double>& pattern = patterns[(dash - 1) % 4];
  std::size_t piece = 0;
  double left = pattern[0];  // of the current piece
  for (std::size_t i = 1; i < points.size(); ++i) {
    cv::Point2d from = points[i - 1];
    const cv::Point2d to = points[i];
    double length = std::hypot(to.x - from.x, to.y - from.y);
    while (length > 1e-9) {
      const double step = std::min(left, length);
      const cv::Point2d until = from + (to - from) * (step / length);
      if (piece % 2 == 0) {
        cv::line(image, cv::Point(cvRound(from.x), cvRound(from.y)),
                 cv::Point(cvRound(until.x), cvRound(until.y)), colour, 2, cv::LINE_AA);
      }
      from = until;
      length -= step;
      left -= step;
      if (left <= 1e-9) {
        piece = (piece + 1) % pattern.size();
        left = pattern[piece];
      }
    }
  }
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!(hi > lo)) return {lo};
  const double raw = (hi - lo) / std::max(1, target - 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= raw) break;
  }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + step * 1e-9; t += step) {
    ticks.push_back(std::abs(t) < step * 1e-9 ? 0.0 : t);
  }
  return ticks;
}

void write_line_plot(const std::string& path, const PlotSpec& spec,
                     const std::vector<PlotSeries>& series) {
  write_line_plot(path, spec, series, {});
}

void write_line_plot(const std::string& path, const PlotSpec& spec,
                     const std::vector<PlotSeries>& series, const std::vector<PlotBand>& bands) {
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo;
  double y_lo = x_lo, y_hi = -x_lo;
  // a band's point counts where its series has a point, and only when both ends are finite
  const auto band_at = [&](std::size_t k, std::size_t i, double& low, double& high) {
    if (k >= bands.size() || i >= bands[k].low.size() || i >= bands[k].high.size()) return false;
    low = bands[k].low[i];
    high = bands[k].high[i];
    return std::isfinite(low) && std::isfinite(high);
  };
  for (std::size_t k = 0; k < series.size(); ++k) {
    const PlotSeries& s = series[k];
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
      x_lo = std::min(x_lo, s.x[i]);
      x_hi = std::max(x_hi, s.x[i]);
      y_lo = std::min(y_lo, s.y[i]);
      y_hi = std::max(y_hi, s.y[i]);
      double low, high;
      if (band_at(k, i, low, high)) {
        y_lo = std::min(y_lo, low);
        y_hi = std::max(y_hi, high);
      }
    }
  }
  if (!std::isfinite(x_lo)) x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;  // no data: empty axes
  if (spec.y_min) y_lo = *spec.y_min;
  if (spec.y_max) y_hi = *spec.y_max;
  if (x_hi <= x_lo) x_hi = x_lo + 1;
  if (y_hi <= y_lo) y_hi = y_lo + 1;
  const double pad = 0.05 * (y_hi - y_lo);
  if (!spec.y_min) y_lo -= pad;
  if (!spec.y_max) y_hi += pad;

  cv::Mat image(spec.height, spec.width, CV_8UC3, cv::Scalar(255, 255, 255));
  // the legend: one or two rows above the frame, or columns to its right
  constexpr int kRow = 16, kSwatch = 24;
  const int left = 70, bottom = spec.height - 50, top = 50;
  const bool legend_beside = series.size() > 2;
  int widest = 0;
  for (const PlotSeries& s : series) widest = std::max(widest, text_width(s.label));
  const int rows_that_fit = std::max(1, (bottom - top) / kRow + 1);
  const int columns = legend_beside && static_cast<int>(series.size()) > rows_that_fit ? 2 : 1;
  const int legend_width = legend_beside ? columns * (kSwatch + widest + 12) + 10 : 0;
  const int right = std::max(left + 100, spec.width - 20 - legend_width);
  auto px = [&](double x) {
    return left + static_cast<int>(std::lround((x - x_lo) / (x_hi - x_lo) * (right - left)));
  };
  auto py = [&](double y) {
    return bottom - static_cast<int>(std::lround((y - y_lo) / (y_hi - y_lo) * (bottom - top)));
  };

  const std::vector<double> xt = nice_ticks(x_lo, x_hi), yt = nice_ticks(y_lo, y_hi);
  const double x_step = xt.size() > 1 ? xt[1] - xt[0] : 1,
               y_step = yt.size() > 1 ? yt[1] - yt[0] : 1;
  for (double t : xt) {
    cv::line(image, {px(t), top}, {px(t), bottom}, kGrid, 1);
    const std::string label = tick_label(t, x_step);
    text(image, label, {px(t) - text_width(label) / 2, bottom + 18});
  }
  for (double t : yt) {
    cv::line(image, {left, py(t)}, {right, py(t)}, kGrid, 1);
    const std::string label = tick_label(t, y_step);
    text(image, label, {left - 8 - text_width(label), py(t) + 5});
  }
  cv::rectangle(image, {left, top}, {right, bottom}, kInk, 1);
  text(image, spec.title, {left, 24}, 0.6, 1);
  text(image, spec.y_label, {left, top - 8});
  text(image, spec.x_label, {(left + right) / 2 - text_width(spec.x_label) / 2, spec.height - 14});

  cv::Mat plot_area = image(cv::Rect(left, top, right - left + 1, bottom - top + 1));
  // the bands first, translucent, under every line
  for (std::size_t k = 0; k < series.size() && k < bands.size(); ++k) {
    const PlotSeries& s = series[k];
    std::vector<cv::Point> upper, lower;
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      double low, high;
      if (!std::isfinite(s.x[i]) || !band_at(k, i, low, high)) continue;
      upper.push_back({px(s.x[i]) - left, py(high) - top});
      lower.push_back({px(s.x[i]) - left, py(low) - top});
    }
    if (upper.size() < 2) continue;
    std::vector<cv::Point> outline(upper.begin(), upper.end());
    outline.insert(outline.end(), lower.rbegin(), lower.rend());
    cv::Mat overlay = plot_area.clone();
    cv::fillPoly(overlay, std::vector<std::vector<cv::Point>>{outline}, colour_of(series, k),
                 cv::LINE_AA);
    cv::addWeighted(overlay, 0.2, plot_area, 0.8, 0.0, plot_area);
  }
  for (std::size_t k = 0; k < series.size(); ++k) {
    const PlotSeries& s = series[k];
    const cv::Scalar colour = colour_of(series, k);
    std::vector<cv::Point> points;
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (std::isfinite(s.x[i]) && std::isfinite(s.y[i])) {
        points.push_back({px(s.x[i]) - left, py(s.y[i]) - top});
      }
    }
    if (points.size() == 1) cv::circle(plot_area, points[0], 3, colour, cv::FILLED, cv::LINE_AA);
    if (points.size() > 1) draw_line(plot_area, points, colour, s.dash);
  }
  // the legend outside the frame, so it never hides data
  const int per_column = (static_cast<int>(series.size()) + columns - 1) / columns;
  for (std::size_t k = 0; k < series.size(); ++k) {
    const int row = legend_beside ? static_cast<int>(k) % per_column : static_cast<int>(k);
    const int column = legend_beside ? static_cast<int>(k) / per_column : 0;
    const int y = legend_beside ? top + 10 + kRow * row : 22 + kRow * row;
    const int x = legend_beside ? right + 16 + column * (kSwatch + widest + 12)
                                : right - text_width(series[k].label) - kSwatch;
    draw_line(image, {{x, y - 4}, {x + 18, y - 4}}, colour_of(series, k), series[k].dash);
    text(image, series[k].label, {x + kSwatch, y});
  }

  std::vector<unsigned char> png;
  if (!cv::imencode(".png", image, png)) throw RuntimeError("cannot encode the plot " + path);
  write_file_atomically(path, std::string(png.begin(), png.end()));
}

}  // namespace ohprl
