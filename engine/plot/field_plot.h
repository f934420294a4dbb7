// A scalar field over a plane as a PNG heat map with a colour bar (viridis), drawn by the program
// itself: ohprl beta-field draws the preference gate over gripper positions with it.
#pragma once

#include <string>
#include <vector>

namespace ohprl {

struct FieldRect {  // an outline drawn over the field, in the field's coordinates
  double x_lo, x_hi, y_lo, y_hi;
  std::string label;
};

struct FieldSpec {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::string value_label;
  double x_lo = 0, x_hi = 1, y_lo = 0, y_hi = 1;  // what the grid spans
  double value_lo = 0, value_hi = 1;              // the colour bar's range
  int cell_pixels = 6;                            // each grid cell's size on screen
};

/// `values[row][column]`: row 0 at y_lo, column 0 at x_lo; every row as long as the first.
/// Writes the PNG atomically. Throws RuntimeError on an empty or ragged grid or a failed write.
void write_field_plot(const std::string& path, const FieldSpec& spec,
                      const std::vector<std::vector<double>>& values,
                      const std::vector<FieldRect>& outlines = {});

}  // namespace ohprl
