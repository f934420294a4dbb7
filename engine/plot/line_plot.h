// Line plots as PNG files, drawn by the program itself so a run's plots need no other tool.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace ohprl {

struct PlotSeries {
  std::string label;
  std::vector<double> x;
  std::vector<double> y;
  int colour =
      -1;  // an index into the palette (a method's own, the same in every figure); -1: by position
  int dash = 0;  // 0 solid, 1 dashed, 2 dotted, 3 dash-dot, 4 long dashes (variants apart)
};

/// The palette's size: colour indices are taken modulo it.
inline constexpr int kPlotColours = 10;

struct PlotSpec {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::optional<double> y_min;  // fixed axis limits; fitted to the data when absent
  std::optional<double> y_max;
  int width = 800;
  int height = 480;
};

/// A shaded band around series k of the same index: from low[i] to high[i] at its x[i] (an
/// interval over seeds, say). Empty: none.
struct PlotBand {
  std::vector<double> low;
  std::vector<double> high;
};

/// Renders the series and writes the PNG atomically. Throws RuntimeError on failure. The legend
/// never covers data: with one or two series it sits above the frame, with more in a column to
/// the frame's right (two columns when one would not fit), the frame narrowed to make room.
void write_line_plot(const std::string& path, const PlotSpec& spec,
                     const std::vector<PlotSeries>& series);
/// The same with bands (bands[k] belongs to series[k]; fewer bands than series is fine).
void write_line_plot(const std::string& path, const PlotSpec& spec,
                     const std::vector<PlotSeries>& series, const std::vector<PlotBand>& bands);

/// Axis tick positions at 1, 2 or 5 times a power of ten, about `target` of them.
[[nodiscard]] std::vector<double> nice_ticks(double lo, double hi, int target = 6);

}  // namespace ohprl
