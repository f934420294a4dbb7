// Occupancy of the workspace from depth scans, on OctoMap: each scan's rays mark the space they
// cross free and their end points occupied (log-odds, OctoMap's defaults), so a map updated
// scan after scan follows objects that move. Only the bounding box is mapped.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <vector>

#include "engine/geometry/volume.h"

namespace octomap {
class OcTree;
}

namespace ohprl::geometry {

class OccupancyMap {
 public:
  OccupancyMap(double resolution, Bounds bounds, double max_range);
  ~OccupancyMap();
  OccupancyMap(OccupancyMap&&) noexcept;
  OccupancyMap& operator=(OccupancyMap&&) noexcept;

  void clear();
  /// Inserts one scan: `points` seen from `origin` (world frame). Rays longer than max_range
  /// only clear space up to it.
  void insert_scan(const Eigen::Vector3f& origin, const std::vector<Eigen::Vector3f>& points);
  /// Calls visit(centre, size) for every occupied leaf inside the bounds.
  void for_each_occupied(const std::function<void(const Eigen::Vector3d&, double)>& visit) const;
  [[nodiscard]] bool occupied(const Eigen::Vector3d& p) const;
  [[nodiscard]] std::size_t occupied_leaves() const;
  [[nodiscard]] double resolution() const noexcept { return resolution_; }
  [[nodiscard]] const Bounds& bounds() const noexcept { return bounds_; }

 private:
  double resolution_;
  Bounds bounds_;
  double max_range_;
  std::unique_ptr<octomap::OcTree> tree_;
};

}  // namespace ohprl::geometry
