#include "engine/geometry/occupancy_map.h"

#include <octomap/OcTree.h>

#include <stdexcept>

namespace ohprl::geometry {
namespace {

octomap::point3d to_octomap(const Eigen::Vector3d& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
}

}  // namespace

OccupancyMap::OccupancyMap(double resolution, Bounds bounds, double max_range)
    : resolution_(resolution), bounds_(bounds), max_range_(max_range) {
  if (!(resolution > 0)) throw std::invalid_argument("OccupancyMap: resolution must be positive");
  clear();
}

OccupancyMap::~OccupancyMap() = default;
OccupancyMap::OccupancyMap(OccupancyMap&&) noexcept = default;
OccupancyMap& OccupancyMap::operator=(OccupancyMap&&) noexcept = default;

void OccupancyMap::clear() {
  tree_ = std::make_unique<octomap::OcTree>(resolution_);
  octomap::point3d low = to_octomap(bounds_.low), high = to_octomap(bounds_.high);
  tree_->setBBXMin(low);
  tree_->setBBXMax(high);
  tree_->useBBXLimit(true);  // updates outside the box are dropped
}

void OccupancyMap::insert_scan(const Eigen::Vector3f& origin,
                               const std::vector<Eigen::Vector3f>& points) {
  octomap::Pointcloud cloud;
  cloud.reserve(points.size());
  for (const Eigen::Vector3f& p : points) cloud.push_back(p.x(), p.y(), p.z());
  // discretize: one ray per distinct end voxel, which is what makes dense scans affordable
  tree_->insertPointCloud(cloud, octomap::point3d(origin.x(), origin.y(), origin.z()), max_range_,
                          /*lazy_eval=*/false, /*discretize=*/true);
}

void OccupancyMap::for_each_occupied(
    const std::function<void(const Eigen::Vector3d&, double)>& visit) const {
  for (auto it = tree_->begin_leafs_bbx(to_octomap(bounds_.low), to_octomap(bounds_.high)),
            end = tree_->end_leafs_bbx();
       it != end; ++it) {
    if (!tree_->isNodeOccupied(*it)) continue;
    const octomap::point3d c = it.getCoordinate();
    visit(Eigen::Vector3d(c.x(), c.y(), c.z()), it.getSize());
  }
}

bool OccupancyMap::occupied(const Eigen::Vector3d& p) const {
  const octomap::OcTreeNode* node = tree_->search(p.x(), p.y(), p.z());
  return node != nullptr && tree_->isNodeOccupied(node);
}

std::size_t OccupancyMap::occupied_leaves() const {
  std::size_t n = 0;
  for_each_occupied([&n](const Eigen::Vector3d&, double) { ++n; });
  return n;
}

}  // namespace ohprl::geometry
