#include "engine/geometry/occupancy_map.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace ohprl::geometry {
namespace {

octomap::point3d to_octomap(const Eigen::Vector3d& p) {
  return {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
}

}  // namespace

OccupancyMap::OccupancyMap(double resolution, Bounds bounds, double max_range, double carve_depth)
    : resolution_(resolution), bounds_(bounds), max_range_(max_range), carve_depth_(carve_depth) {
  if (!(resolution > 0)) throw std::invalid_argument("OccupancyMap: resolution must be positive");
  clear();
}

OccupancyMap::~OccupancyMap() = default;
OccupancyMap::OccupancyMap(OccupancyMap&&) noexcept = default;
OccupancyMap& OccupancyMap::operator=(OccupancyMap&&) noexcept = default;

void OccupancyMap::clear() {
  if (tree_ != nullptr) {
    // forget what was seen, keeping the nodes: freeing and reallocating tens of thousands of
    // them at every reset costs more than the scans that follow. Just below the occupancy
    // threshold reads as unknown does: not occupied, and one hit makes it occupied.
    const float unknown = tree_->getOccupancyThresLog() - 1e-3f;
    for (auto it = tree_->begin_leafs(), end = tree_->end_leafs(); it != end; ++it) {
      it->setLogOdds(unknown);
    }
    occupied_.clear();
    return;
  }
  tree_ = std::make_unique<octomap::OcTree>(resolution_);
  octomap::point3d low = to_octomap(bounds_.low), high = to_octomap(bounds_.high);
  tree_->setBBXMin(low);
  tree_->setBBXMax(high);
  tree_->useBBXLimit(true);  // updates outside the box are dropped
  occupied_.clear();
}

// The part of the segment a -> b inside the box (slab method); false when it misses the box.
bool clip(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Bounds& box,
          Eigen::Vector3d& from, Eigen::Vector3d& to) {
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector3d d = b - a;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (a[k] < box.low[k] || a[k] > box.high[k]) return false;
      continue;
    }
    double lo = (box.low[k] - a[k]) / d[k], hi = (box.high[k] - a[k]) / d[k];
    if (lo > hi) std::swap(lo, hi);
    t0 = std::max(t0, lo);
    t1 = std::min(t1, hi);
    if (t0 > t1) return false;
  }
  from = a + t0 * d;
  to = a + t1 * d;
  return true;
}

void OccupancyMap::insert_scan(const Eigen::Vector3f& origin_f,
                               const std::vector<Eigen::Vector3f>& points) {
  // OctoMap's insertPointCloud, with each ray first clipped to the mapped box: a camera outside
  // the box (the front one) would otherwise walk every ray's voxels up to the box for nothing.
  // One ray per distinct end voxel (OctoMap's "discretize"); free space is what the rays cross
  // and no end point occupies.
  const Eigen::Vector3d origin = origin_f.cast<double>();
  octomap::KeySet ends, free;
  std::vector<Eigen::Vector3d> targets;
  targets.reserve(points.size());
  for (const Eigen::Vector3f& pf : points) {
    Eigen::Vector3d p = pf.cast<double>();
    const double length = (p - origin).norm();
    const bool hit = length <= max_range_;
    if (!hit) p = origin + (p - origin) * (max_range_ / length);
    octomap::OcTreeKey key;
    if (!tree_->coordToKeyChecked(to_octomap(p), key)) continue;
    if (hit && bounds_.contains(p)) {
      if (!ends.insert(key).second) continue;  // this end voxel's ray was cast already
    }
    targets.push_back(p);
  }
  octomap::KeyRay ray;
  for (const Eigen::Vector3d& p : targets) {
    Eigen::Vector3d start = origin, from, to;
    const double length = (p - origin).norm();
    if (carve_depth_ > 0.0 && length > carve_depth_)
      start = p + (origin - p) * (carve_depth_ / length);
    if (!clip(start, p, bounds_, from, to)) continue;
    if (tree_->computeRayKeys(to_octomap(from), to_octomap(to), ray))
      free.insert(ray.begin(), ray.end());
  }
  const auto track = [this](const octomap::OcTreeKey& key, const octomap::OcTreeNode* node) {
    if (node != nullptr && tree_->isNodeOccupied(node)) {
      occupied_.insert(key);
    } else {
      occupied_.erase(key);
    }
  };
  for (const octomap::OcTreeKey& key : free) {
    if (ends.find(key) == ends.end()) track(key, tree_->updateNode(key, false, /*lazy_eval=*/true));
  }
  for (const octomap::OcTreeKey& key : ends)
    track(key, tree_->updateNode(key, true, /*lazy_eval=*/true));
  // Inner nodes are left stale (lazy evaluation without the final updateInnerOccupancy, which
  // walks the whole tree): every query here is at the finest depth.
}

void OccupancyMap::for_each_occupied(
    const std::function<void(const Eigen::Vector3d&, double)>& visit) const {
  for (const octomap::OcTreeKey& key : occupied_) {
    const octomap::point3d c = tree_->keyToCoord(key);
    const Eigen::Vector3d centre(c.x(), c.y(), c.z());
    if (bounds_.contains(centre)) visit(centre, resolution_);
  }
}

bool OccupancyMap::occupied(const Eigen::Vector3d& p) const {
  const octomap::OcTreeNode* node = tree_->search(p.x(), p.y(), p.z());
  return node != nullptr && tree_->isNodeOccupied(node);
}

std::size_t OccupancyMap::occupied_leaves() const {
  return occupied_.size();
}

}  // namespace ohprl::geometry
