// MuJoCo geoms as an Embree scene: one scene body per MuJoCo body that has visible geoms, its
// geoms triangulated in the body's frame (primitives tessellated, meshes as they are), posed
// from mjData's xpos/xmat. Geoms MuJoCo's own mj_ray skips (alpha 0) are left out too.
#pragma once

#include <mujoco/mujoco.h>

#include <functional>

#include "components/safety.h"

namespace ohprl::safety {

/// The mask (ray_mask::*) of MuJoCo body `body`.
using BodyMask = std::function<unsigned(int body)>;

/// Builds the scene, posed at `data`. Throws std::invalid_argument naming a geom whose type it
/// cannot triangulate (height fields).
EntityRayScene build_ray_scene(const mjModel* model, const mjData* data, const BodyMask& mask,
                               int segments = geometry::kDefaultSegments);
/// Moves every body to its pose in `data` and commits.
void update_ray_scene(EntityRayScene& scene, const mjData* data);

}  // namespace ohprl::safety
