// @system demonstration_recorder
// Records demonstrations for D_p: each step (s, the executed action normalised, r, d, s') joins
// its entity's episode, with s and s' from the observe phase (Observation::previous, ::values),
// so the last step keeps its true s'. An episode is kept when it ends in success and dropped
// otherwise. When `episodes` successful episodes are kept (or `max_attempts` have ended) it asks
// the run to stop (RunControl); at the end of the run it writes what it kept to `path`, Ctrl-C
// included. Pipelines declare it in their `demonstrate` mode (pipelines/base/arm.yaml).
#pragma once

#include <cstdint>
#include <string>

#include "components/arm.h"
#include "components/episode.h"
#include "components/operator.h"
#include "engine/core/run_control.h"
#include "engine/core/typed_system.h"
#include "engine/pipeline/params.h"
#include "systems/learn/demonstrations.h"

namespace ohprl {

/// What a demonstration recorder holds: the episodes under way and what was kept.
struct DemonstrationRecording {
  OHPRL_RESOURCE(DemonstrationRecording);
  learn::Demonstrations kept;                    // successful episodes' transitions
  std::vector<learn::Demonstrations> under_way;  // per entity
  std::int64_t kept_episodes = 0, dropped_episodes = 0;
  std::string path;  // where finish() wrote them, or empty
};

class DemonstrationRecorder final
    : public TypedSystem<Phase::record, const Observation, const ExecutedAction, const StepOutcome,
                         const ActionScale, const ObservationLayout, DemonstrationRecording,
                         RunControl> {
 public:
  struct Params {
    std::string path;
    std::int64_t episodes = 20;
    std::int64_t max_attempts = 0;
    template <class V>
    void visit(V& v) {
      v("path", path, Spec("demonstration file written at the end; empty: kept in memory only"));
      v("episodes", episodes, Spec("successful episodes to keep; the run stops then").min(1));
      v("max_attempts", max_attempts,
        Spec("episodes after which it gives up; 0: five times `episodes`").min(0));
    }
  };
  explicit DemonstrationRecorder(Params params) : params_(std::move(params)) {}
  void prepare(SystemContext& context) const override;
  void run(SystemContext& context, const View& data) const override;
  void finish(SystemContext& context) const override;

 private:
  Params params_;
};

}  // namespace ohprl
