// @system reward_features
// The reward classifier's input for the step just taken, from a feature provider
// (systems/reward/feature_provider.h). `source: sensors` reads the named observation features
// from the state the step left; the list must not, and cannot, hold the simulator's success flag:
// only what a sensor on a real arm could measure is offered. `source: images` reads the
// image_encoder's features of the cameras named (the paper's image classifier), followed by the
// robot's own sensors named in `proprioception` (TCP, joints, gripper, wrist force: never object
// or goal state), as a vision policy observes both. With `encoder`, source images encodes those
// cameras' images with that frozen encoder instead of reading the image_encoder's (and `map_grid`
// as image_encoder's, or `labels`: what its training head predicts, a button's travel seen in the
// picture): the classifier's own encoder, the policy's left as it is.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "components/reward.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"
#include "systems/reward/feature_provider.h"

namespace ohprl {

class RewardFeatureSystem final
    : public TypedSystem<Phase::observe, RewardFeatures, Created<RewardFeatureLayout>> {
 public:
  struct Params {
    std::string source = "sensors";
    std::vector<std::string> features;
    std::vector<std::string> proprioception;
    std::string encoder;
    int map_grid = 0;
    bool labels = false;
    template <class V>
    void visit(V& v) {
      v("source", source, Spec("the feature provider").one_of({"sensors", "images"}));
      v("features", features,
        Spec("feature names, in order: observation_builder's for source sensors, the "
             "image_encoder's cameras for source images")
            .required());
      v("proprioception", proprioception,
        Spec("source images only: the robot's own sensor features after the cameras' "
             "(observation_builder's names; no object or goal state)"));
      v("encoder", encoder,
        Spec("source images only: an encoder file of its own for these cameras (as "
             "image_encoder's; ONNX with ImageNet's normalisation, mean-pooled); empty: the "
             "image_encoder's features"));
      v("map_grid", map_grid,
        Spec("with encoder, ohprl's own only: each last-layer map's means over a G x G grid "
             "after its keypoints, as image_encoder's (0: none)")
            .range(0, 64));
      v("labels", labels,
        Spec("with encoder, ohprl's own only: what its label head predicts (the labels it was "
             "trained on, as `ohprl encoder train` on one camera keeps them) instead of its "
             "features"));
    }
  };
  explicit RewardFeatureSystem(Params params);
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  void declare_extra(Declaration& d) const override;
  Params params_;
  std::unique_ptr<FeatureProvider> provider_;
};

}  // namespace ohprl
