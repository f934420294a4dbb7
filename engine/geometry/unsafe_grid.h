// The unsafe region as a dense voxel grid over the workspace bounds: each cell holds 0 (safe) or
// a label saying why it is unsafe (an obstacle's inflated occupancy, or keep-out volume k).
// Dense because it is rebuilt at every map update and queried many times per tick: a cell
// lookup is an index computation, and a clearance query visits cells in growing shells.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <vector>

#include "engine/geometry/volume.h"

namespace ohprl::geometry {

class UnsafeGrid {
 public:
  static constexpr std::uint8_t kSafe = 0;
  static constexpr std::uint8_t kObstacle = 1;
  static constexpr std::uint8_t kFirstKeepOut = 2;  // keep-out volume k is kFirstKeepOut + k

  UnsafeGrid(Bounds bounds, double resolution);

  void clear();
  /// Marks every cell whose centre lies within `margin` of the cube (centre, size) as an obstacle.
  void mark_inflated(const Eigen::Vector3d& centre, double size, double margin);
  /// Gives every cell whose centre lies inside `volume` the label (kSafe clears it).
  void mark(const Volume& volume, std::uint8_t label);

  /// The label at p; kSafe outside the bounds (the workspace box is the arbiter's limit).
  [[nodiscard]] std::uint8_t label_at(const Eigen::Vector3d& p) const;
  /// Distance from p to the nearest unsafe cell (to the cell's surface, 0 inside one), at most
  /// `max_distance`; `label` receives that cell's label when not null (kSafe when none).
  [[nodiscard]] double clearance(const Eigen::Vector3d& p, double max_distance,
                                 std::uint8_t* label = nullptr) const;
  [[nodiscard]] std::size_t unsafe_cells() const;
  [[nodiscard]] double resolution() const noexcept { return resolution_; }
  [[nodiscard]] const Bounds& bounds() const noexcept { return bounds_; }

 private:
  [[nodiscard]] Eigen::Vector3i cell_of(const Eigen::Vector3d& p) const;
  [[nodiscard]] Eigen::Vector3d centre_of(const Eigen::Vector3i& c) const;
  [[nodiscard]] bool inside(const Eigen::Vector3i& c) const {
    return (c.array() >= 0).all() && (c.array() < size_.array()).all();
  }
  [[nodiscard]] std::size_t index(const Eigen::Vector3i& c) const {
    return static_cast<std::size_t>(c.x()) +
           static_cast<std::size_t>(size_.x()) *
               (static_cast<std::size_t>(c.y()) +
                static_cast<std::size_t>(size_.y()) * static_cast<std::size_t>(c.z()));
  }

  Bounds bounds_;
  double resolution_;
  Eigen::Vector3i size_;
  std::vector<std::uint8_t> labels_;
};

}  // namespace ohprl::geometry
