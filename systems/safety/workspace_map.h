// @system workspace_map
// Builds each entity's occupancy map from the depth scans on the first step of an episode (a
// fresh map: the scene was just reset) and adds new scans to it every `update_period` ticks
// (0: only at resets). After each change it rebuilds the unsafe region: occupied space inflated
// by `inflation`, plus the task's keep-out volumes, minus its allowed volumes (the contacts the
// task needs, such as the corridor above the bell's button). Volumes are placed relative to a
// body's position when the map is built, with world axes; cylinders stand upright.
#pragma once

#include <string>
#include <vector>

#include "components/episode.h"
#include "components/safety.h"
#include "components/sim.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

// WorkspaceMaps is written and Created: made in prepare(), rebuilt during ticks
class WorkspaceMapUpdate final
    : public TypedSystem<Phase::sense, WorkspaceMaps, Created<WorkspaceMaps>, const DepthScans,
                         const EpisodeClock, const MujocoScene, const SimState> {
 public:
  struct VolumeParams {
    std::string name;
    std::string body;  // empty: the world
    std::string shape = "cylinder";
    std::vector<double> offset = {0.0, 0.0, 0.0};
    std::vector<double> half_extents = {0.0, 0.0, 0.0};
    double radius = 0.0;
    double inner_radius = 0.0;
    double z_low = 0.0;
    double z_high = 0.0;
    template <class V>
    void visit(V& v) {
      v("name", name, Spec("what the region is, for SafetyStatus and the logs").required());
      v("body", body, Spec("body it moves with (its position at each map build); empty: world"));
      v("shape", shape, Spec("region shape").one_of({"box", "cylinder"}));
      v("offset", offset, Spec("centre from the body's origin, world axes, m").length(3));
      v("half_extents", half_extents, Spec("box half sizes, m").length(3));
      v("radius", radius, Spec("cylinder radius, m").min(0));
      v("inner_radius", inner_radius,
        Spec("cylinder: > 0 leaves a hollow core (a ring), m").min(0));
      v("z_low", z_low, Spec("cylinder bottom above the centre, m"));
      v("z_high", z_high, Spec("cylinder top above the centre, m"));
    }
  };
  struct Params {
    double resolution = 0.01;
    std::vector<double> bounds_low = {0.2, -0.45, 0.0};
    std::vector<double> bounds_high = {0.9, 0.45, 0.5};
    double max_range = 1.5;
    double inflation = 0.01;
    double carve_depth = 0.2;
    int update_period = 5;
    std::vector<VolumeParams> keep_out;
    std::vector<VolumeParams> allowed;
    template <class V>
    void visit(V& v) {
      v("resolution", resolution, Spec("voxel edge, m").above(0));
      v("bounds_low", bounds_low, Spec("lower corner of the mapped box, m").length(3));
      v("bounds_high", bounds_high, Spec("upper corner of the mapped box, m").length(3));
      v("max_range", max_range, Spec("depth readings beyond this only clear space, m").above(0));
      v("inflation", inflation, Spec("margin added around occupied space, m").min(0));
      v("carve_depth", carve_depth,
        Spec("free space cleared along the last this much of each ray, m; 0: the whole ray")
            .min(0));
      v("update_period", update_period,
        Spec("ticks between map updates; 0: only at resets").min(0));
      v("keep_out", keep_out, Spec("regions unsafe whatever the scans say"));
      v("allowed", allowed, Spec("regions never unsafe: the contacts the task needs"));
    }
  };
  explicit WorkspaceMapUpdate(Params params);
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  Params params_;
};

}  // namespace ohprl
