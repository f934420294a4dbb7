// Triangle meshes of the primitive shapes, for ray casting and clearance queries. Curved
// surfaces are inscribed polygons: with `segments` around a circle of radius r the surface lies
// at most r (1 - cos(pi / segments)) inside the true one (0.07 mm for r = 6 cm, 64 segments).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace ohprl::geometry {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;
  std::vector<std::array<unsigned, 3>> triangles;  // counter-clockwise seen from outside

  /// Appends `other` moved by `pose` (other's frame expressed in this mesh's frame).
  void append(const TriangleMesh& other, const Eigen::Isometry3f& pose);
  [[nodiscard]] bool empty() const noexcept { return triangles.empty(); }
};

inline constexpr int kDefaultSegments = 64;

/// Axis-aligned box centred on the origin with the given half extents.
TriangleMesh box_mesh(const Eigen::Vector3f& half_extents);
/// Ellipsoid centred on the origin (a sphere when the radii are equal).
TriangleMesh ellipsoid_mesh(const Eigen::Vector3f& radii, int segments = kDefaultSegments);
/// Cylinder along z, centred on the origin, capped.
TriangleMesh cylinder_mesh(float radius, float half_height, int segments = kDefaultSegments);
/// Capsule along z: a cylinder of the given half height with hemispherical caps.
TriangleMesh capsule_mesh(float radius, float half_height, int segments = kDefaultSegments);
/// Rectangle in the z = 0 plane facing +z.
TriangleMesh plane_mesh(float half_x, float half_y);

}  // namespace ohprl::geometry
