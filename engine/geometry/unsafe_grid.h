// The unsafe region as a dense voxel grid over the workspace bounds: each cell holds 0 (safe) or
// a label saying why it is unsafe (an obstacle's inflated occupancy, or keep-out volume k).
// Dense because it is rebuilt at every map update and queried many times per tick: a cell
// lookup is an index computation. Cells are grouped in blocks of 4 x 4 x 4 that count their
// unsafe cells, so a clearance query skips empty space a block at a time.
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
  /// A cube centred on a cell centre (a map voxel, when the bounds are whole voxels from the
  /// origin) takes a precomputed stencil.
  void mark_inflated(const Eigen::Vector3d& centre, double size, double margin);
  /// Gives every cell whose centre lies inside `volume` the label (kSafe clears it).
  void mark(const Volume& volume, std::uint8_t label);

  /// The label at p; kSafe outside the bounds (the workspace box is the arbiter's limit).
  [[nodiscard]] std::uint8_t label_at(const Eigen::Vector3d& p) const;
  /// Distance from p to the nearest unsafe cell (to the cell's surface, 0 inside one), at most
  /// `max_distance`; `label` receives that cell's label when not null (kSafe when none), and
  /// `nearest` the closest point of that cell.
  [[nodiscard]] double clearance(const Eigen::Vector3d& p, double max_distance,
                                 std::uint8_t* label = nullptr,
                                 Eigen::Vector3d* nearest = nullptr) const;
  [[nodiscard]] std::size_t unsafe_cells() const;
  /// Calls visit(centre, label) for every unsafe cell, x fastest, then y, then z (the viewer
  /// draws runs along x as one box).
  template <class Visit>
  void for_each_unsafe(Visit&& visit) const {
    for (int z = 0; z < size_.z(); ++z) {
      for (int y = 0; y < size_.y(); ++y) {
        for (int x = 0; x < size_.x(); ++x) {
          const Eigen::Vector3i c(x, y, z);
          const std::uint8_t label = labels_[index(c)];
          if (label != kSafe) visit(centre_of(c), label);
        }
      }
    }
  }
  [[nodiscard]] double resolution() const noexcept { return resolution_; }
  [[nodiscard]] const Bounds& bounds() const noexcept { return bounds_; }

 private:
  [[nodiscard]] Eigen::Vector3i cell_of(const Eigen::Vector3d& p) const;
  [[nodiscard]] Eigen::Vector3d centre_of(const Eigen::Vector3i& c) const;
  [[nodiscard]] bool inside(const Eigen::Vector3i& c) const {
    return (c.array() >= 0).all() && (c.array() < size_.array()).all();
  }
  [[nodiscard]] static std::size_t flat(const Eigen::Vector3i& c, const Eigen::Vector3i& size) {
    return static_cast<std::size_t>(c.x()) +
           static_cast<std::size_t>(size.x()) *
               (static_cast<std::size_t>(c.y()) +
                static_cast<std::size_t>(size.y()) * static_cast<std::size_t>(c.z()));
  }
  [[nodiscard]] std::size_t index(const Eigen::Vector3i& c) const { return flat(c, size_); }
  void set(const Eigen::Vector3i& c, std::uint8_t label);
  void mark_inflated_exact(const Eigen::Vector3d& centre, double size, double margin);

  static constexpr int kBlock = 4;
  Bounds bounds_;
  double resolution_;
  Eigen::Vector3i size_;
  Eigen::Vector3i blocks_;
  std::vector<std::uint8_t> labels_;
  std::vector<std::uint16_t> block_unsafe_;  // unsafe cells per block
  std::vector<Eigen::Vector3i> stencil_;     // mark_inflated's cell offsets, for:
  double stencil_size_ = -1.0, stencil_margin_ = -1.0;
};

}  // namespace ohprl::geometry
