// The unsafe region as few boxes: a software GL draws each geom at a cost of its own, and a
// table's inflated obstacle is thousands of cells. The cells are first coarsened to the display's
// resolution (a coarse cell is drawn when any of its cells is unsafe, with the highest label
// among them: a keep-out volume shows over an obstacle), then merged greedily into runs along x,
// runs of the same extent into slabs along y, and slabs into blocks along z. Every box holds
// coarse cells of one label only, and together they cover exactly the coarse cells.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "sessions/viewer_protocol.h"

namespace ohprl::viewer {

struct RegionBox {
  std::array<double, 3> centre{};
  std::array<double, 3> half_size{};
  std::uint8_t label = 0;
};

/// `resolution`: the display's cell size (m); at most the region's own cell, nothing coarsens.
[[nodiscard]] std::vector<RegionBox> merge_cells(const Region& region, double resolution = 0.0);

}  // namespace ohprl::viewer
