#include "engine/geometry/unsafe_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ohprl::geometry {

UnsafeGrid::UnsafeGrid(Bounds bounds, double resolution) : bounds_(bounds), resolution_(resolution) {
  if (!(resolution > 0)) throw std::invalid_argument("UnsafeGrid: resolution must be positive");
  const Eigen::Vector3d extent = bounds.high - bounds.low;
  if ((extent.array() <= 0).any()) throw std::invalid_argument("UnsafeGrid: empty bounds");
  size_ = (extent / resolution).array().ceil().cast<int>().max(1);
  labels_.assign(static_cast<std::size_t>(size_.prod()), kSafe);
}

void UnsafeGrid::clear() { std::fill(labels_.begin(), labels_.end(), kSafe); }

Eigen::Vector3i UnsafeGrid::cell_of(const Eigen::Vector3d& p) const {
  return ((p - bounds_.low) / resolution_).array().floor().cast<int>();
}

Eigen::Vector3d UnsafeGrid::centre_of(const Eigen::Vector3i& c) const {
  return bounds_.low + (c.cast<double>().array() + 0.5).matrix() * resolution_;
}

void UnsafeGrid::mark_inflated(const Eigen::Vector3d& centre, double size, double margin) {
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
        std::uint8_t& label = labels_[index(c)];
        if (label == kSafe) label = kObstacle;  // a keep-out label says more: keep it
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
        if (volume.contains(centre_of(c))) labels_[index(c)] = label;
      }
    }
  }
}

std::uint8_t UnsafeGrid::label_at(const Eigen::Vector3d& p) const {
  const Eigen::Vector3i c = cell_of(p);
  return inside(c) ? labels_[index(c)] : kSafe;
}

double UnsafeGrid::clearance(const Eigen::Vector3d& p, double max_distance,
                             std::uint8_t* label) const {
  const Eigen::Vector3i centre = cell_of(p);
  const int reach = static_cast<int>(std::ceil(max_distance / resolution_)) + 1;
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * resolution_);
  double best = max_distance;
  std::uint8_t best_label = kSafe;
  // shells of growing Chebyshev radius r: a cell of shell r is at least (r - 1) cells away
  for (int r = 0; r <= reach; ++r) {
    if ((r - 1) * resolution_ >= best) break;
    for (int dz = -r; dz <= r; ++dz) {
      for (int dy = -r; dy <= r; ++dy) {
        const bool face = std::abs(dz) == r || std::abs(dy) == r;
        for (int dx = -r; dx <= r; dx += face ? 1 : std::max(1, 2 * r)) {
          const Eigen::Vector3i c = centre + Eigen::Vector3i(dx, dy, dz);
          if (!inside(c)) continue;
          const std::uint8_t l = labels_[index(c)];
          if (l == kSafe) continue;
          const double d = ((p - centre_of(c)).cwiseAbs() - half).cwiseMax(0.0).norm();
          if (d < best) {
            best = d;
            best_label = l;
          }
        }
      }
    }
  }
  if (label != nullptr) *label = best_label;
  return best;
}

std::size_t UnsafeGrid::unsafe_cells() const {
  return static_cast<std::size_t>(
      std::count_if(labels_.begin(), labels_.end(), [](std::uint8_t l) { return l != kSafe; }));
}

}  // namespace ohprl::geometry
