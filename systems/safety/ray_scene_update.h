// @system ray_scene
// Keeps each entity's Embree scene posed like its MuJoCo bodies: every tick, one transform per
// body and a refit of the top level. The arm's bodies are masked ray_mask::kRobot and the
// handled bodies (objects the task moves on purpose, with their children) kHandled, so the depth
// cameras that build the map see neither; everything else is kMapped.
#pragma once

#include <string>
#include <vector>

#include "components/safety.h"
#include "components/sim.h"
#include "engine/core/typed_system.h"
#include "engine/geometry/triangle_mesh.h"
#include "engine/pipeline/params.h"

namespace ohprl {

// RayScenes is written and Created: built in prepare(), posed every tick
class RaySceneUpdate final : public TypedSystem<Phase::sense, RayScenes, Created<RayScenes>,
                                                const MujocoScene, const SimState> {
 public:
  struct Params {
    std::vector<std::string> handled_bodies;
    int segments = geometry::kDefaultSegments;
    template <class V>
    void visit(V& v) {
      v("handled_bodies", handled_bodies,
        Spec("bodies the task moves on purpose: not obstacles, never mapped"));
      v("segments", segments, Spec("segments around a round geom's circumference").range(8, 256));
    }
  };
  explicit RaySceneUpdate(Params params) : params_(std::move(params)) {}
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  Params params_;
};

}  // namespace ohprl
