// @system reward_classifier
// The learned success detector. Each step, P(success) of the state the step left comes from the
// model (systems/reward/reward_model.h); success is P > threshold for `consecutive` steps in a
// row. With `reward: classifier` that verdict replaces the task judge's: the step's reward, the
// success termination and the episode's return come from the classifier, while failures (the
// bell tipped, the table pushed) and the time limit stay the judge's. With
// `reward: ground_truth` the judge's outcome stands and the classifier only watches. Either way
// the judge's success is kept beside the verdict and every disagreement is counted
// (RewardVerdict; episode_log's reward_classifier records them per episode).
// A model trained on other features than the pipeline's reward_features is refused at start.
// It must run after the task's judge: both write StepOutcome, so within the judge phase the file
// order decides, and a classifier listed first would have its verdict overwritten. Give it
// `after: [judge]` (pipelines/press_bell_classifier.yaml does).
#pragma once

#include <memory>
#include <string>

#include "components/reward.h"
#include "engine/core/data_registry.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"
#include "systems/reward/reward_model.h"

namespace ohprl {

/// The loaded model, made in prepare() and only read after.
struct RewardClassifierModel {
  OHPRL_RESOURCE(RewardClassifierModel);
  std::shared_ptr<const RewardModel> model;
  double threshold = 0.5;  // the one in use (the model's unless the pipeline sets one)
};

class RewardClassifier final
    : public TypedSystem<Phase::judge, const RewardFeatures, const RewardFeatureLayout,
                         RewardVerdict, Created<RewardClassifierModel>> {
 public:
  struct Params {
    std::string model;
    std::string reward = "classifier";
    double threshold = 0.0;
    std::int64_t consecutive = 1;
    template <class V>
    void visit(V& v) {
      v("model", model, Spec("the classifier file (ohprl reward-classifier train)").required());
      v("reward", reward,
        Spec("classifier: its verdict is the reward and ends episodes; ground_truth: the task "
             "judge's stands and disagreements are only counted")
            .one_of({"classifier", "ground_truth"}));
      v("threshold", threshold,
        Spec("success when P(success) is above this; 0: the threshold stored in the model")
            .range(0, 0.9999));
      v("consecutive", consecutive,
        Spec("steps in a row above the threshold before a success is declared").range(1, 100));
    }
  };
  explicit RewardClassifier(Params params) : params_(std::move(params)) {}
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  void declare_extra(Declaration& d) const override;
  Params params_;
};

}  // namespace ohprl
