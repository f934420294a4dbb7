// ohprl demos: record successful episodes of a pipeline's expert as a demonstration file that
// prefills D_p (the pipeline's demonstrate mode; sessions/recording.h).
#include "apps/ohprl/commands.h"
#include "sessions/recording.h"

namespace ohprl::cli {
namespace {

int demos(const Args& args) {
  sessions::DemonstrationRequest request;
  request.pipeline = recording_choice(args);
  const auto path = args.value("out");
  if (!path) throw UsageError("--out FILE is required");
  request.path = *path;
  request.episodes = args.integer("episodes", 1).value_or(20);
  request.max_attempts = args.integer("max-attempts", 1).value_or(0);
  return sessions::demonstrate(request);
}

}  // namespace

Command demos_command() {
  CommandSpec spec;
  spec.name = "demos";
  spec.summary = "record successful episodes as demonstrations for D_p";
  spec.positionals = {"PIPELINE"};
  spec.flags = pipeline_flags();
  spec.flags.push_back({"out", "FILE", "demonstration file to write (safetensors)"});
  spec.flags.push_back({"max-attempts", "N", "give up after N episodes (default 5 x --episodes)"});
  spec.details =
      "Runs the pipeline in its demonstrate mode (default; --mode picks another: the task's\n"
      "expert acts, nobody takes over) until --episodes successful episodes (default 20) are\n"
      "recorded; failed ones are dropped. The file names the observation layout and action\n"
      "size; the learner's D_p prefill refuses a file that does not match. Ctrl-C writes the\n"
      "episodes recorded so far.\n"
      "Example: ohprl demos pipelines/tasks/press_bell.yaml --episodes 20 --out demos.safetensors";
  return {spec, demos};
}

}  // namespace ohprl::cli
