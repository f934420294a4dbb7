// Occupancy of the workspace from depth scans, on OctoMap: each scan's rays mark the space they
// cross free and their end points occupied (log-odds, OctoMap's defaults), so a map updated
// scan after scan follows objects that move. Only the bounding box is mapped, and only at the
// finest depth: the tree's inner nodes are not kept up to date (nothing here reads them).
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <vector>

#include "engine/geometry/volume.h"

#include <octomap/OcTreeKey.h>

namespace octomap {
class OcTree;
}

namespace ohprl::geometry {

class OccupancyMap {
 public:
  /// `carve_depth` > 0 clears only the last carve_depth metres of each ray before its hit (space
  /// far in front of a surface is left as it was): the cost of a scan is its ray lengths in
  /// voxels, and the unsafe region only needs the space near surfaces right.
  OccupancyMap(double resolution, Bounds bounds, double max_range, double carve_depth = 0.0);
  ~OccupancyMap();
  OccupancyMap(OccupancyMap&&) noexcept;
  OccupancyMap& operator=(OccupancyMap&&) noexcept;

  /// Forgets every observation: the whole box reads free until scanned again.
  void clear();
  /// Inserts one scan: `points` seen from `origin` (world frame). Rays longer than max_range
  /// only clear space up to it.
  void insert_scan(const Eigen::Vector3f& origin, const std::vector<Eigen::Vector3f>& points);
  /// Calls visit(centre, size) for every occupied voxel inside the bounds (size: the resolution).
  void for_each_occupied(const std::function<void(const Eigen::Vector3d&, double)>& visit) const;
  [[nodiscard]] bool occupied(const Eigen::Vector3d& p) const;
  [[nodiscard]] std::size_t occupied_leaves() const;
  [[nodiscard]] double resolution() const noexcept { return resolution_; }
  [[nodiscard]] const Bounds& bounds() const noexcept { return bounds_; }

 private:
  double resolution_;
  Bounds bounds_;
  double max_range_;
  double carve_depth_;
  std::unique_ptr<octomap::OcTree> tree_;
  octomap::KeySet occupied_;  // voxels now occupied: visiting them skips the free space
};

}  // namespace ohprl::geometry
