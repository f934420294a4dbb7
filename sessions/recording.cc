#include "sessions/recording.h"

#include <iostream>

#include "engine/core/errors.h"
#include "engine/run/run_loop.h"
#include "engine/run/stop_signal.h"
#include "systems/learn/demonstration_recorder.h"
#include "systems/reward/reward_label_recorder.h"

namespace ohprl::sessions {
namespace {

constexpr std::uint64_t kUntilTheRecorderStops = ~std::uint64_t{0};

// the recorder of `type` in the choice's mode, and the pipeline with `settings` applied to it
Pipeline with_recorder(const PipelineChoice& choice, const std::string& type, const char* why,
                       const std::vector<std::pair<std::string, ConfigOverride>>& settings) {
  const std::string name = the_system_of_type(load(choice), type, why);
  std::vector<ConfigOverride> extra;
  for (const auto& [param, value] : settings) {
    ConfigOverride o = value;
    o.path = "systems." + name + ".params." + param;
    extra.push_back(o);
  }
  return load(choice, extra);
}

}  // namespace

DemonstrationResult record_demonstrations(const DemonstrationRequest& request) {
  PipelineChoice choice = request.pipeline;
  if (choice.mode.empty()) choice.mode = "demonstrate";
  const std::string origin = "recording demonstrations";
  const Pipeline pipeline =
      with_recorder(choice, "demonstration_recorder", "recording demonstrations",
                    {{"path", set_string("", request.path, origin)},
                     {"episodes", {"", std::to_string(request.episodes), origin}},
                     {"max_attempts", {"", std::to_string(request.max_attempts), origin}}});
  PipelineRun run(pipeline, nullptr);
  run.run(kUntilTheRecorderStops);
  run.finish();  // the file, whatever stopped the run
  const DemonstrationRecording& r = run.world().resource<DemonstrationRecording>();
  DemonstrationResult result;
  result.kept = r.kept_episodes;
  result.dropped = r.dropped_episodes;
  result.transitions = r.kept.count();
  result.complete = r.kept_episodes >= request.episodes;
  result.interrupted = !result.complete && stop_requested();
  return result;
}

int demonstrate(const DemonstrationRequest& request) {
  install_stop_handlers();
  const DemonstrationResult r = record_demonstrations(request);
  std::cout << r.kept << " successful episodes (" << r.dropped << " failed, dropped), "
            << r.transitions << " transitions in " << request.path << "\n";
  if (r.complete) return kExitOk;
  std::cerr << "ohprl demos: " << (r.interrupted ? "stopped" : "gave up") << " after "
            << r.kept + r.dropped << " episodes with " << r.kept << " of " << request.episodes
            << " successes\n";
  return r.interrupted ? kExitInterrupted : kExitFailure;
}

int record_labels(const LabelRequest& request) {
  install_stop_handlers();
  if (request.label != "detector" && request.label != "operator") {
    throw UsageError("--label is detector or operator, not '" + request.label + "'");
  }
  PipelineChoice choice = request.pipeline;
  if (systems_of_type(load({choice.file, "", choice.overrides}), "reward_features").empty()) {
    throw UsageError(choice.file +
                     ": the pipeline has no reward_features system, so there is nothing to label "
                     "(add one; see pipelines/press_bell_classifier.yaml)");
  }
  if (choice.mode.empty())
    choice.mode = request.label == "operator" ? "label_by_operator" : "label";
  const std::string origin = "recording reward labels";
  const Pipeline pipeline =
      with_recorder(choice, "reward_label_recorder", "recording reward labels",
                    {{"path", set_string("", request.path, origin)},
                     {"label", {"", request.label, origin}},
                     {"episodes", {"", std::to_string(request.episodes), origin}},
                     {"pipeline", set_string("", choice.file, origin)}});
  PipelineRun run(pipeline, nullptr);
  run.run(kUntilTheRecorderStops);
  run.finish();
  const LabelRecording& r = run.world().resource<LabelRecording>();
  std::cout << r.labels.count() << " labelled steps (" << r.labels.positives()
            << " successes) from " << r.episodes << " episodes in " << request.path << "\n";
  return stop_requested() && r.episodes < request.episodes ? kExitInterrupted : kExitOk;
}

}  // namespace ohprl::sessions
