// What `ohprl train` and `ohprl eval` share: the systems a training pipeline runs only while
// training, and the overrides that turn it into an evaluation (the mean action, nobody taking
// over, the learner frozen).
#pragma once

#include <string>
#include <vector>

#include "apps/ohprl/cli_args.h"
#include "engine/pipeline/pipeline.h"
#include "systems/learn/demo_collector.h"

namespace ohprl::cli {

/// Systems of pipelines/base/ohp.yaml that learn or intervene; off for demonstrations and
/// evaluation.
inline const std::vector<std::string> kTrainingOnlySystems = {
    "operator", "reference", "recorder", "sample", "base", "online_gate", "preference_gate",
    "guided",   "publish"};

/// The training pipeline as an evaluation: learned policy's mean action, no operator, no
/// learning (the pipeline must have those systems: it is a training run's pipeline.yaml).
[[nodiscard]] std::vector<ConfigOverride> evaluation_overrides();

/// A checkpoint (positional 0; UsageError when missing) and the pipeline it was trained with
/// (--pipeline, default the run's pipeline.yaml), loaded as an evaluation with `extra` and then
/// the --set overrides: what `ohprl eval` and `ohprl beta-field` start from.
struct CheckpointPipeline {
  std::string checkpoint;
  std::string run_directory;  // where the checkpoint lies
  std::string file;           // the pipeline file loaded
  Pipeline pipeline;
};
[[nodiscard]] CheckpointPipeline load_evaluation(const Args& args,
                                                 std::vector<ConfigOverride> extra = {});

/// The names of the pipeline's systems of `type`, in schedule order.
[[nodiscard]] std::vector<std::string> systems_of_type(const Pipeline& pipeline,
                                                       const std::string& type);

/// `pipeline` (loaded as the user gave it) as a labelling run for `ohprl record-rewards`: its
/// reward classifiers off (the judge's success stands: it is what is recorded), and the systems
/// of kTrainingOnlySystems it has off, the operator's takeovers too, except a person at a
/// SpaceMouse when `keep_operator` (their success key labels the steps).
[[nodiscard]] std::vector<ConfigOverride> labelling_overrides(const Pipeline& pipeline,
                                                              bool keep_operator);

/// The training pipeline with its task's scripted expert as the policy and the learning and
/// intervening systems off: the run that records demonstrations.
[[nodiscard]] std::vector<ConfigOverride> demonstration_overrides();

/// Runs `pipeline` until `wanted` successful episodes are kept or `max_episodes` have finished
/// (or Ctrl-C); what was collected either way.
[[nodiscard]] learn::DemoCollector collect_demonstrations(const Pipeline& pipeline,
                                                          std::size_t wanted,
                                                          std::size_t max_episodes);

}  // namespace ohprl::cli
