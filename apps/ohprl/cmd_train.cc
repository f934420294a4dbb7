// ohprl train: demonstrations for D_p, then training with the simulated operator; a checkpoint
// at the end and on Ctrl-C, from which --resume continues (sessions/training_session.h).
#include "apps/ohprl/commands.h"
#include "sessions/training_session.h"

namespace ohprl::cli {
namespace {

int train(const Args& args) {
  sessions::TrainRequest request;
  request.pipeline = pipeline_choice(args, /*positional=*/args.positional_count() > 0);
  request.out = args.value("out").value_or("");
  request.view = args.has("view");
  request.screenshot = args.value("screenshot").value_or("");
  request.resume = args.value("resume").value_or("");
  request.demonstrations = args.integer("demos", 1).value_or(20);
  if (request.resume.empty() && args.positional_count() == 0) {
    throw UsageError("name a training pipeline, or --resume DIR");
  }
  return sessions::train(request);
}

}  // namespace

Command train_command() {
  CommandSpec spec;
  spec.name = "train";
  spec.summary = "OHP-RL training with the simulated operator; checkpoint, metrics, plots";
  spec.optional_positionals = {"PIPELINE"};  // not with --resume
  spec.flags = pipeline_flags();
  spec.flags.push_back({"out", "DIR", "run directory (default runs/<name>-<time>)"});
  spec.flags.push_back({"resume", "DIR", "continue the run in DIR from its checkpoint"});
  spec.flags.push_back({"demos", "N", "successful expert episodes recorded for D_p (default 20)"});
  for (FlagSpec& f : view_flags()) spec.flags.push_back(std::move(f));
  spec.details =
      "Records --demos successful episodes of the task's expert into DIR/demos.safetensors (the\n"
      "pipeline's demonstrate mode; they prefill D_p), then trains for run.ticks environment\n"
      "steps: run.training sync runs run.updates_per_step learner iterations after each step\n"
      "(reproducible), async runs the learner on its own thread. DIR receives pipeline.yaml,\n"
      "checkpoint.safetensors, metrics.csv, learner.csv, summary.json, plots/*.png and\n"
      "profile.*. Ctrl-C or SIGTERM stops at the next step and writes the checkpoint;\n"
      "`ohprl train --resume DIR` continues from it.\n"
      "Example: ohprl train pipelines/press_bell.yaml --ticks 20000 --workers 2";
  return {spec, train};
}

}  // namespace ohprl::cli
