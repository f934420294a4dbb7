// @system episode_log
// Appends one record per finished episode. Space for `reserve` records is made in prepare(),
// so the log does not allocate during a run of that many episodes.
#pragma once

#include <cstdint>

#include "components/episode.h"
#include "engine/core/run_control.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"

namespace ohprl {

class EpisodeLogger final : public TypedSystem<Phase::record, const StepOutcome, const EpisodeClock,
                                               EpisodeLog, RunControl> {
 public:
  struct Params {
    std::int64_t reserve = 10000;
    bool task_events = false;
    bool interventions = false;
    bool reward_classifier = false;
    template <class V>
    void visit(V& v) {
      v("reserve", reserve, Spec("records preallocated").range(0, 1e8));
      v("task_events", task_events, Spec("record why episodes ended (needs a task's TaskStatus)"));
      v("interventions", interventions,
        Spec(
            "count the operator's takeover steps and segments (needs the arbiter's Intervention)"));
      v("reward_classifier", reward_classifier,
        Spec("record the detector's success and the classifier's false positives and negatives "
             "(needs a reward_classifier's RewardVerdict)"));
    }
  };
  explicit EpisodeLogger(Params params) : params_(params) {}
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;

 private:
  void declare_extra(Declaration& d) const override;
  Params params_;
};

}  // namespace ohprl
