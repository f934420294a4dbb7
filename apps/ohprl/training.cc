#include "apps/ohprl/training.h"

#include <algorithm>
#include <filesystem>

#include "engine/run/run_loop.h"
#include "systems/register_builtin.h"

namespace ohprl::cli {
namespace {

std::vector<ConfigOverride> without_training(const char* why) {
  std::vector<ConfigOverride> out;
  for (const std::string& name : kTrainingOnlySystems) {
    out.push_back({"systems." + name + ".enabled", "false", why});
  }
  out.push_back({"systems.arbiter.params.operator", "false", why});
  out.push_back({"systems.log.params.interventions", "false", why});
  return out;
}

}  // namespace

std::vector<ConfigOverride> evaluation_overrides() {
  std::vector<ConfigOverride> out = without_training("ohprl eval");
  out.push_back({"policies.learned.params.mode", "mean", "ohprl eval"});
  return out;
}

CheckpointPipeline load_evaluation(const Args& args, std::vector<ConfigOverride> extra) {
  namespace fs = std::filesystem;
  CheckpointPipeline out;
  out.checkpoint = args.positional(0);
  if (!fs::exists(out.checkpoint)) throw UsageError("no checkpoint at '" + out.checkpoint + "'");
  out.run_directory = fs::path(out.checkpoint).parent_path().string();
  out.file = args.value("pipeline").value_or(out.run_directory + "/pipeline.yaml");
  std::vector<ConfigOverride> overrides = evaluation_overrides();
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  for (const std::string& text : args.values("set")) overrides.push_back(parse_override(text));
  out.pipeline = load_pipeline(out.file, builtin_registry(), overrides);
  // success as the task's detector sees it; a reward classifier still watches and is scored
  const std::vector<std::string> classifiers = systems_of_type(out.pipeline, "reward_classifier");
  if (!classifiers.empty()) {
    std::vector<ConfigOverride> truth;
    for (const std::string& name : classifiers) {
      truth.push_back({"systems." + name + ".params.reward", "ground_truth", "ohprl eval"});
    }
    overrides.insert(overrides.begin(), truth.begin(), truth.end());
    out.pipeline = load_pipeline(out.file, builtin_registry(), overrides);
  }
  return out;
}

std::vector<std::string> systems_of_type(const Pipeline& pipeline, const std::string& type) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < pipeline.schedule->size(); ++i) {
    if (pipeline.schedule->entry(i).type == type) names.push_back(pipeline.schedule->entry(i).name);
  }
  return names;
}

std::vector<ConfigOverride> labelling_overrides(const Pipeline& pipeline, bool keep_operator) {
  const char* why = "ohprl record-rewards";
  std::vector<ConfigOverride> out;
  const std::vector<std::string> people = systems_of_type(pipeline, "spacemouse_operator");
  auto off = [&](const std::string& name) {
    if (pipeline.schedule->find(name) == pipeline.schedule->size()) return false;
    return !(keep_operator && std::find(people.begin(), people.end(), name) != people.end());
  };
  for (const std::string& name : kTrainingOnlySystems) {
    if (off(name)) out.push_back({"systems." + name + ".enabled", "false", why});
  }
  if (!keep_operator) {
    for (const std::string& name : systems_of_type(pipeline, "intervention_arbiter")) {
      out.push_back({"systems." + name + ".params.operator", "false", why});
    }
  }
  for (const std::string& name : systems_of_type(pipeline, "episode_log")) {
    out.push_back({"systems." + name + ".params.interventions", "false", why});
    out.push_back({"systems." + name + ".params.reward_classifier", "false", why});
  }
  for (const std::string& name : systems_of_type(pipeline, "reward_classifier")) {
    out.push_back({"systems." + name + ".enabled", "false", why});
  }
  return out;
}

std::vector<ConfigOverride> demonstration_overrides() {
  std::vector<ConfigOverride> out = without_training("ohprl train (demonstrations)");
  out.push_back({"run.policy", "expert", "ohprl train (demonstrations)"});
  return out;
}

learn::DemoCollector collect_demonstrations(const Pipeline& pipeline, std::size_t wanted,
                                            std::size_t max_episodes) {
  PipelineRun run(pipeline, nullptr);
  learn::DemoCollector collector(run.world());
  run.run(~std::uint64_t{0}, [&](std::uint64_t) {
    collector.observe(run.world());
    return collector.kept_episodes() < wanted &&
           collector.kept_episodes() + collector.dropped_episodes() < max_episodes;
  });
  return collector;
}

}  // namespace ohprl::cli
