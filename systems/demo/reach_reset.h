// @system reach_reset
// Starts a new episode for every entity whose episode ended: mass at rest at a random point,
// target at a random point at least `min_distance` away. prepare() starts the first episodes.
#pragma once

#include "components/episode.h"
#include "components/point_mass.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class ReachReset final
    : public TypedSystem<Phase::record, const StepOutcome, PointMass, ReachTarget, EpisodeClock> {
 public:
  struct Params {
    double spawn_half_size = 0.8;
    double min_distance = 0.3;
    template <class V>
    void visit(V& v) {
      v("spawn_half_size", spawn_half_size, Spec("starts and targets within +/- this, m").above(0));
      v("min_distance", min_distance,
        Spec("least start-to-target distance, m; at most spawn_half_size").min(0));
    }
  };
  explicit ReachReset(Params params);
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  void reset(SystemContext& context, const View& data, bool only_finished) const;
  Params params_;
};

}  // namespace ohprl
