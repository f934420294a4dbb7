// @system depth_camera
// Depth images of the scene's MuJoCo cameras (the wrist and the fixed front camera by default)
// by Embree ray packets of 16 (rtcIntersect16), turned into world-frame point clouds. Every
// `period` ticks, and on the first step of every episode, so the map built at a reset sees the
// new scene. The rays see only ray_mask::kMapped bodies: the arm and the handled objects are
// filtered out (as MoveIt's self-filter does), so they neither occlude nor enter the map.
#pragma once

#include <string>
#include <vector>

#include "components/episode.h"
#include "components/safety.h"
#include "components/sim.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class DepthCamera final : public TypedSystem<Phase::sense, const RayScenes, const MujocoScene,
                                             const SimState, const EpisodeClock, DepthScans> {
 public:
  struct CameraParams {
    std::string name;
    int width = 32;
    int height = 24;
    template <class V>
    void visit(V& v) {
      v("name", name, Spec("MuJoCo camera name").required());
      v("width", width, Spec("pixels").range(1, 4096));
      v("height", height, Spec("pixels").range(1, 4096));
    }
  };
  struct Params {
    std::vector<CameraParams> cameras = {{"wrist", 24, 18}, {"front", 32, 24}};
    double max_range = 1.5;
    int period = 10;
    template <class V>
    void visit(V& v) {
      v("cameras", cameras, Spec("MuJoCo cameras and their resolutions").required());
      v("max_range", max_range, Spec("farthest depth reading, m").above(0));
      v("period", period, Spec("ticks between scans (and at every episode start)").min(1));
    }
  };
  explicit DepthCamera(Params params);
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  Params params_;
};

}  // namespace ohprl
