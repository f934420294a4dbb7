// @system reward_label_recorder
// Records a reward classifier's training data: every step's RewardFeatures (the state it left,
// sensed in the observe phase) with a success label, from the task's detector (StepOutcome) or
// from the operator's success key held during the step (`label: operator`, OperatorLabel).
// Episodes are kept whole, numbered in the order they finish; once `episodes` have finished it
// asks the run to stop, and at the end of the run it writes them to `path` (Ctrl-C included).
// Pipelines declare it in their `label` modes (pipelines/base/arm.yaml).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "components/episode.h"
#include "components/reward.h"
#include "engine/core/run_control.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"
#include "systems/reward/reward_labels.h"

namespace ohprl {

/// What a label recorder holds: whole episodes, and each entity's episode under way.
struct LabelRecording {
  OHPRL_RESOURCE(LabelRecording);
  RewardLabels labels;
  std::vector<RewardLabels> under_way;  // per entity
  std::int64_t episodes = 0;            // finished and kept
};

class RewardLabelRecorder final
    : public TypedSystem<Phase::record, const RewardFeatures, const RewardFeatureLayout,
                         const StepOutcome, LabelRecording, RunControl> {
 public:
  struct Params {
    std::string path;
    std::string label = "detector";
    std::int64_t episodes = 100;
    std::string pipeline;  // recorded in the file: the pipeline the labels came from
    template <class V>
    void visit(V& v) {
      v("path", path, Spec("label file written at the end; empty: kept in memory only"));
      v("label", label,
        Spec("the success label: the task's detector, or the operator's success key")
            .one_of({"detector", "operator"}));
      v("episodes", episodes, Spec("episodes to record; the run stops then").min(1));
      v("pipeline", pipeline, Spec("the pipeline file named in the label file"));
    }
  };
  explicit RewardLabelRecorder(Params params) : params_(std::move(params)) {}
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;
  void finish(SystemContext& context) const override;

 private:
  void declare_extra(Declaration& d) const override;
  Params params_;
};

}  // namespace ohprl
