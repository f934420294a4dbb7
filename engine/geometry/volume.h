// Axis-aligned regions of space: boxes, and vertical cylinders or rings (a ring is a cylinder
// with its core removed). Keep-out and allowed regions of a task are made of these.
#pragma once

#include <Eigen/Core>
#include <algorithm>

namespace ohprl::geometry {

struct Bounds {
  Eigen::Vector3d low = Eigen::Vector3d::Zero();
  Eigen::Vector3d high = Eigen::Vector3d::Zero();
  [[nodiscard]] bool contains(const Eigen::Vector3d& p) const {
    return (p.array() >= low.array()).all() && (p.array() <= high.array()).all();
  }
};

struct Volume {
  enum class Shape { box, cylinder };
  Shape shape = Shape::box;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  // box
  double radius = 0.0;                                     // cylinder: outer radius
  double inner_radius = 0.0;                               // cylinder: > 0 makes it a ring
  double z_low = 0.0, z_high = 0.0;                        // cylinder: world heights of its ends

  [[nodiscard]] bool contains(const Eigen::Vector3d& p) const {
    if (shape == Shape::box) return ((p - center).cwiseAbs().array() <= half_extents.array()).all();
    if (p.z() < z_low || p.z() > z_high) return false;
    const double r = (p.head<2>() - center.head<2>()).norm();
    return r <= radius && r >= inner_radius;
  }
  [[nodiscard]] Bounds bounds() const {
    if (shape == Shape::box) return {center - half_extents, center + half_extents};
    return {{center.x() - radius, center.y() - radius, z_low},
            {center.x() + radius, center.y() + radius, z_high}};
  }
};

}  // namespace ohprl::geometry
