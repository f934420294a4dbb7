#include "engine/geometry/unsafe_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ohprl::geometry {

UnsafeGrid::UnsafeGrid(Bounds bounds, double resolution)
    : bounds_(bounds), resolution_(resolution) {
  if (!(resolution > 0)) throw std::invalid_argument("UnsafeGrid: resolution must be positive");
  const Eigen::Vector3d extent = bounds.high - bounds.low;
  if ((extent.array() <= 0).any()) throw std::invalid_argument("UnsafeGrid: empty bounds");
  size_ = (extent / resolution).array().ceil().cast<int>().max(1);
  blocks_ = (size_.array() + kBlock - 1) / kBlock;
  labels_.assign(static_cast<std::size_t>(size_.prod()), kSafe);
  block_unsafe_.assign(static_cast<std::size_t>(blocks_.prod()), 0);
}

void UnsafeGrid::clear() {
  std::fill(labels_.begin(), labels_.end(), kSafe);
  std::fill(block_unsafe_.begin(), block_unsafe_.end(), 0);
}

void UnsafeGrid::set(const Eigen::Vector3i& c, std::uint8_t label) {
  std::uint8_t& cell = labels_[index(c)];
  const bool was = cell != kSafe, is = label != kSafe;
  cell = label;
  std::uint16_t& count = block_unsafe_[flat(c / kBlock, blocks_)];
  if (is && !was) ++count;
  if (was && !is) --count;
}

Eigen::Vector3i UnsafeGrid::cell_of(const Eigen::Vector3d& p) const {
  return ((p - bounds_.low) / resolution_).array().floor().cast<int>();
}

Eigen::Vector3d UnsafeGrid::centre_of(const Eigen::Vector3i& c) const {
  return bounds_.low + (c.cast<double>().array() + 0.5).matrix() * resolution_;
}

void UnsafeGrid::mark_inflated(const Eigen::Vector3d& centre, double size, double margin) {
  const Eigen::Vector3i home = cell_of(centre);
  if ((centre_of(home) - centre).cwiseAbs().maxCoeff() > 1e-6) {
    mark_inflated_exact(centre, size, margin);  // not on the grid's cell centres
    return;
  }
  // the cells within margin of a cube of this size are the same offsets every time: keep them
  if (size != stencil_size_ || margin != stencil_margin_) {
    stencil_.clear();
    const int reach = static_cast<int>(std::ceil((0.5 * size + margin) / resolution_));
    const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * size);
    for (int z = -reach; z <= reach; ++z) {
      for (int y = -reach; y <= reach; ++y) {
        for (int x = -reach; x <= reach; ++x) {
          const Eigen::Vector3d offset = Eigen::Vector3d(x, y, z) * resolution_;
          if (((offset.cwiseAbs() - half).cwiseMax(0.0)).norm() <= margin + 1e-9)
            stencil_.emplace_back(x, y, z);
        }
      }
    }
    stencil_size_ = size;
    stencil_margin_ = margin;
  }
  for (const Eigen::Vector3i& offset : stencil_) {
    const Eigen::Vector3i c = home + offset;
    if (inside(c) && labels_[index(c)] == kSafe) set(c, kObstacle);  // a keep-out label says more
  }
}

void UnsafeGrid::mark_inflated_exact(const Eigen::Vector3d& centre, double size, double margin) {
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * size);
  const Eigen::Vector3i lo = cell_of(centre - half - Eigen::Vector3d::Constant(margin)).cwiseMax(0);
  const Eigen::Vector3i hi = cell_of(centre + half + Eigen::Vector3d::Constant(margin))
                                 .cwiseMin(size_ - Eigen::Vector3i::Ones());
  for (int z = lo.z(); z <= hi.z(); ++z) {
    for (int y = lo.y(); y <= hi.y(); ++y) {
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const Eigen::Vector3i c(x, y, z);
        // distance from the cell centre to the cube
        const Eigen::Vector3d gap = ((centre_of(c) - centre).cwiseAbs() - half).cwiseMax(0.0);
        if (gap.norm() > margin) continue;
        if (labels_[index(c)] == kSafe) set(c, kObstacle);  // a keep-out label says more: keep it
      }
    }
  }
}

void UnsafeGrid::mark(const Volume& volume, std::uint8_t label) {
  const Bounds b = volume.bounds();
  const Eigen::Vector3i lo = cell_of(b.low).cwiseMax(0);
  const Eigen::Vector3i hi = cell_of(b.high).cwiseMin(size_ - Eigen::Vector3i::Ones());
  for (int z = lo.z(); z <= hi.z(); ++z) {
    for (int y = lo.y(); y <= hi.y(); ++y) {
      for (int x = lo.x(); x <= hi.x(); ++x) {
        const Eigen::Vector3i c(x, y, z);
        if (volume.contains(centre_of(c))) set(c, label);
      }
    }
  }
}

std::uint8_t UnsafeGrid::label_at(const Eigen::Vector3d& p) const {
  const Eigen::Vector3i c = cell_of(p);
  return inside(c) ? labels_[index(c)] : kSafe;
}

double UnsafeGrid::clearance(const Eigen::Vector3d& p, double max_distance, std::uint8_t* label,
                             Eigen::Vector3d* nearest) const {
  const double block_edge = kBlock * resolution_;
  const Eigen::Vector3i home =
      cell_of(p).cwiseMax(0).cwiseMin(size_ - Eigen::Vector3i::Ones()) / kBlock;
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * resolution_);
  double best = max_distance;
  std::uint8_t best_label = kSafe;
  Eigen::Vector3d best_point = p;
  // distance from p to an axis-aligned box
  const auto gap = [&p](const Eigen::Vector3d& low, const Eigen::Vector3d& high) {
    return (low - p).cwiseMax(p - high).cwiseMax(0.0).norm();
  };
  const auto visit_block = [&](const Eigen::Vector3i& b) {
    if (block_unsafe_[flat(b, blocks_)] == 0) return;
    const Eigen::Vector3d low = bounds_.low + b.cast<double>() * block_edge;
    if (gap(low, low + Eigen::Vector3d::Constant(block_edge)) >= best) return;
    const Eigen::Vector3i first = b * kBlock;
    const Eigen::Vector3i last =
        (first + Eigen::Vector3i::Constant(kBlock - 1)).cwiseMin(size_ - Eigen::Vector3i::Ones());
    for (int z = first.z(); z <= last.z(); ++z) {
      for (int y = first.y(); y <= last.y(); ++y) {
        for (int x = first.x(); x <= last.x(); ++x) {
          const Eigen::Vector3i c(x, y, z);
          const std::uint8_t l = labels_[index(c)];
          if (l == kSafe) continue;
          const Eigen::Vector3d centre = centre_of(c);
          const double d = gap(centre - half, centre + half);
          if (d < best) {
            best = d;
            best_label = l;
            best_point = p.cwiseMax(centre - half).cwiseMin(centre + half);
          }
        }
      }
    }
  };
  // shells of blocks at growing Chebyshev radius r: a block of shell r is at least (r - 1)
  // block edges away when p is in the grid (anywhere in its own block); one more when p is
  // outside and its home block is only the nearest one
  const double outside = gap(bounds_.low, bounds_.high);
  const int reach = static_cast<int>(std::ceil((max_distance + outside) / block_edge)) + 1;
  for (int r = 0; r <= reach; ++r) {
    if ((r - (outside > 0 ? 2 : 1)) * block_edge - outside >= best) break;
    for (int dz = -r; dz <= r; ++dz) {
      for (int dy = -r; dy <= r; ++dy) {
        const bool face = std::abs(dz) == r || std::abs(dy) == r;
        for (int dx = -r; dx <= r; dx += face ? 1 : std::max(1, 2 * r)) {
          const Eigen::Vector3i b = home + Eigen::Vector3i(dx, dy, dz);
          if ((b.array() < 0).any() || (b.array() >= blocks_.array()).any()) continue;
          visit_block(b);
        }
      }
    }
  }
  if (label != nullptr) *label = best_label;
  if (nearest != nullptr) *nearest = best_point;
  return best;
}

std::size_t UnsafeGrid::unsafe_cells() const {
  return static_cast<std::size_t>(
      std::count_if(labels_.begin(), labels_.end(), [](std::uint8_t l) { return l != kSafe; }));
}

}  // namespace ohprl::geometry
