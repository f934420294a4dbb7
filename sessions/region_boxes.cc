#include "sessions/region_boxes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace ohprl::viewer {
namespace {

struct Block {  // cell index ranges, inclusive
  std::array<int, 3> low{}, high{};
  std::uint8_t label = 0;
};

// merges blocks that agree on everything but `axis` and touch along it
std::vector<Block> merge_along(std::vector<Block> blocks, int axis) {
  const auto key = [axis](const Block& b) {
    std::array<int, 5> k{};
    int n = 0;
    for (int a = 0; a < 3; ++a) {
      if (a == axis) continue;
      k[static_cast<std::size_t>(n++)] = b.low[static_cast<std::size_t>(a)];
      k[static_cast<std::size_t>(n++)] = b.high[static_cast<std::size_t>(a)];
    }
    k[4] = b.label;
    return k;
  };
  const auto ax = static_cast<std::size_t>(axis);
  std::sort(blocks.begin(), blocks.end(), [&](const Block& a, const Block& b) {
    const auto ka = key(a), kb = key(b);
    return ka != kb ? ka < kb : a.low[ax] < b.low[ax];
  });
  std::vector<Block> merged;
  for (const Block& b : blocks) {
    if (!merged.empty() && key(merged.back()) == key(b) &&
        merged.back().high[ax] + 1 == b.low[ax]) {
      merged.back().high[ax] = b.high[ax];
    } else {
      merged.push_back(b);
    }
  }
  return merged;
}

}  // namespace

std::vector<RegionBox> merge_cells(const Region& region, double resolution) {
  const std::size_t n = region.labels.size();
  if (n == 0 || region.cell <= 0) return {};
  std::array<double, 3> origin{};
  origin.fill(std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t a = 0; a < 3; ++a)
      origin[a] = std::min(origin[a], double{region.centres[3 * i + a]});
  }
  const int k = std::max(1, static_cast<int>(std::lround(resolution / region.cell)));
  const double cell = region.cell * k;
  std::vector<Block> cells(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t a = 0; a < 3; ++a) {
      const int c =
          static_cast<int>(std::lround((region.centres[3 * i + a] - origin[a]) / region.cell));
      cells[i].low[a] = cells[i].high[a] = c / k;
    }
    cells[i].label = region.labels[i];
  }
  // one entry per coarse cell, with its highest label
  std::sort(cells.begin(), cells.end(), [](const Block& a, const Block& b) {
    return a.low != b.low ? a.low < b.low : a.label > b.label;
  });
  cells.erase(std::unique(cells.begin(), cells.end(),
                          [](const Block& a, const Block& b) { return a.low == b.low; }),
              cells.end());
  std::vector<Block> blocks = merge_along(merge_along(merge_along(std::move(cells), 0), 1), 2);
  std::vector<RegionBox> boxes;
  boxes.reserve(blocks.size());
  for (const Block& b : blocks) {
    RegionBox box;
    for (std::size_t a = 0; a < 3; ++a) {
      // a coarse cell's low corner is its first fine cell's low corner
      const double start = origin[a] - region.cell / 2.0;
      box.centre[a] = start + cell * (b.low[a] + b.high[a] + 1) / 2.0;
      box.half_size[a] = cell * (b.high[a] - b.low[a] + 1) / 2.0;
    }
    box.label = b.label;
    boxes.push_back(box);
  }
  return boxes;
}

}  // namespace ohprl::viewer
