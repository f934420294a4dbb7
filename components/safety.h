// Workspace safety: the ray-casting scene of each entity, its depth scans, its occupancy and
// unsafe-region maps, and the verdict on the proposed action.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "engine/core/data_registry.h"
#include "engine/geometry/occupancy_map.h"
#include "engine/geometry/ray_scene.h"
#include "engine/geometry/unsafe_grid.h"

namespace ohprl {

/// Ray masks of the bodies in a RayScenes scene.
namespace ray_mask {
inline constexpr unsigned kMapped = 1u;   // static scenery and obstacles: what the map holds
inline constexpr unsigned kRobot = 2u;    // the arm: never mapped (the self-filter)
inline constexpr unsigned kHandled = 4u;  // objects the task moves on purpose: not obstacles
inline constexpr unsigned kAll = ~0u;
}  // namespace ray_mask

/// One entity's MuJoCo geometry as an Embree scene, posed at the last sense phase.
struct EntityRayScene {
  geometry::RayScene scene;
  std::vector<int> mujoco_body;  // per scene body: the MuJoCo body it mirrors
};

struct RayScenes {
  OHPRL_RESOURCE(RayScenes);
  std::vector<EntityRayScene> entities;
};

/// The points one camera saw (world frame), from its origin.
struct DepthScan {
  std::string camera;
  Eigen::Vector3f origin = Eigen::Vector3f::Zero();
  std::vector<Eigen::Vector3f> points;  // hits only; capacity fixed at width x height
  std::uint64_t tick = 0;               // when it was taken
};

struct DepthScans {
  OHPRL_COMPONENT(DepthScans);
  std::vector<DepthScan> cameras;  // in the order the depth_camera system lists them
};

/// One entity's maps: occupancy from the scans, and the unsafe region derived from it.
struct WorkspaceMap {
  geometry::OccupancyMap occupancy;
  geometry::UnsafeGrid unsafe;
  std::vector<std::string> keep_out_names;  // label kFirstKeepOut + k is keep_out_names[k]
  std::uint64_t built_tick = 0;
  std::int64_t updates = 0;
};

struct WorkspaceMaps {
  OHPRL_RESOURCE(WorkspaceMaps);
  std::vector<WorkspaceMap> entities;
};

enum class SafetyReason : std::uint8_t { none, obstacle, keep_out };

/// The unsafe check's verdict on the proposed action of an entity.
struct SafetyStatus {
  OHPRL_COMPONENT(SafetyStatus);
  bool unsafe = false;    // the gripper is in the unsafe region, or the next step takes it there
  bool imminent = false;  // continuing the proposed motion reaches it within the horizon
  SafetyReason reason = SafetyReason::none;
  int keep_out = -1;  // which keep-out volume, when reason is keep_out
  double clearance = std::numeric_limits<double>::infinity();  // m, gripper to unsafe region
  int steps_to_violation = -1;  // steps of the proposed motion until it enters; -1: not within
};

[[nodiscard]] const char* to_string(SafetyReason reason);

}  // namespace ohprl
