// A set of rigid bodies for Embree ray casting: each body is a triangle mesh in its own frame,
// placed in the world by a pose that can change every tick (an Embree instance per body, so a
// move costs a transform and a top-level refit, not a rebuild). Bodies carry a mask; a ray hits
// only bodies whose mask shares a bit with the ray's (the Debian Embree is built with ray masks).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <limits>
#include <memory>
#include <vector>

#include "engine/geometry/triangle_mesh.h"

struct RTCDeviceTy;
struct RTCSceneTy;
struct RTCGeometryTy;

namespace ohprl::geometry {

struct RayHit {
  float distance = std::numeric_limits<float>::infinity();  // along the unit direction
  int body = -1;                                            // -1: nothing within range
  int part = -1;  // the caller's id of the triangle's source (a MuJoCo geom), -1 when none
  Eigen::Vector3f normal = Eigen::Vector3f::Zero();  // unit, world frame, of the triangle hit
  [[nodiscard]] bool hit() const noexcept { return body >= 0; }
};

/// 16 rays, structure of arrays, for rtcIntersect16. `active[i]` false skips ray i.
struct RayPacket16 {
  std::array<float, 16> ox{}, oy{}, oz{}, dx{}, dy{}, dz{};  // direction: unit length
  std::array<float, 16> max_distance{};
  std::array<bool, 16> active{};
};

class RayScene {
 public:
  RayScene();
  ~RayScene();
  RayScene(RayScene&&) noexcept;
  RayScene& operator=(RayScene&&) noexcept;
  RayScene(const RayScene&) = delete;
  RayScene& operator=(const RayScene&) = delete;

  /// Adds a body; `parts[t]` names triangle t's source (same length as mesh.triangles, or
  /// empty). Returns the body's index. Bodies are added before the first commit().
  int add_body(const TriangleMesh& mesh, unsigned mask, std::vector<int> parts = {});
  void set_pose(int body, const Eigen::Isometry3f& pose);
  /// Makes the poses set since the last commit visible to the queries.
  void commit();

  [[nodiscard]] int body_count() const noexcept { return static_cast<int>(bodies_.size()); }
  [[nodiscard]] RayHit cast(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
                            float max_distance, unsigned mask = ~0u) const;
  void cast16(const RayPacket16& packet, unsigned mask, std::array<RayHit, 16>& hits) const;

 private:
  struct Body {
    RTCSceneTy* scene = nullptr;        // the mesh in the body's frame
    RTCGeometryTy* instance = nullptr;  // its placement in the top-level scene
    std::vector<int> parts;
    Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();  // for normals: Embree's are local
  };
  std::shared_ptr<RTCDeviceTy> device_;
  RTCSceneTy* top_ = nullptr;
  std::vector<Body> bodies_;

  void fill(RayHit& hit, unsigned body, unsigned primitive,
            const Eigen::Vector3f& local_normal) const;
};

}  // namespace ohprl::geometry
