// ohprl eval: a trained policy's mean action, nobody taking over, over N episodes: the success
// rate and the mean execution time (sessions/evaluation_session.h).
#include "apps/ohprl/commands.h"
#include "sessions/evaluation_session.h"

namespace ohprl::cli {
namespace {

int eval(const Args& args) {
  sessions::EvalRequest request;
  request.checkpoint = args.positional(0);
  request.pipeline = args.value("pipeline").value_or("");
  request.overrides = set_overrides(args);
  request.episodes = args.integer("episodes", 1).value_or(50);
  if (auto seed = args.integer("seed", 0)) request.seed = static_cast<std::uint64_t>(*seed);
  request.out = args.value("out").value_or("");
  request.view = args.has("view");
  request.sample = args.has("sample");
  request.screenshot = args.value("screenshot").value_or("");
  request.json = args.value("json").value_or("");
  request.video = args.value("video").value_or("");
  return sessions::evaluate(request);
}

}  // namespace

Command eval_command() {
  CommandSpec spec;
  spec.name = "eval";
  spec.summary = "evaluate a training checkpoint: mean action, no intervention";
  spec.positionals = {"CHECKPOINT|RUN_DIR"};
  spec.flags = {{"episodes", "N", "episodes to run (default 50)"},
                {"seed", "S", "the evaluation's seed (default the run's)"},
                {"pipeline", "FILE", "pipeline to evaluate in (default the run's pipeline.yaml)"},
                {"out", "DIR", "output directory (default <run>/eval-<time>)"},
                {"json", "FILE", "also write {episodes, success_rate, mean_time_s} here"},
                {"sample", "", "act as in training (a sample of the policy), not by its mean"},
                {"video", "FILE.mp4", "record entity 0 from the front camera"},
                {"set", "KEY=VALUE", "override a pipeline key", true}};
  for (FlagSpec& f : view_flags()) spec.flags.push_back(std::move(f));
  spec.details =
      "Loads the pipeline in its evaluate mode (pipelines/base/ohp.yaml: the policy's mean\n"
      "action, the operator, the recorder and the learner off, success by the task's detector),\n"
      "restores the checkpoint and prints the success rate and the mean execution time of the\n"
      "successful episodes in simulated seconds. With --sample the policy acts as it did in\n"
      "training (a sample; SiLRI's fixed-sigma noise; a sample where training used the mean),\n"
      "as HIL-SERL's evaluation does; the default, the mean action, is the paper's protocol.\n"
      "Example: ohprl eval runs/press_bell-20261213-101500/checkpoint.safetensors --episodes 50";
  return {spec, eval};
}

}  // namespace ohprl::cli
