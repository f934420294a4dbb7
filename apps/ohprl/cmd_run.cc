// ohprl run: run a pipeline and leave its resolved file, metrics, plots and profile in a
// directory (sessions/pipeline_session.h).
#include "apps/ohprl/commands.h"
#include "sessions/pipeline_session.h"

namespace ohprl::cli {
namespace {

int run(const Args& args) {
  sessions::RunRequest request;
  request.pipeline = pipeline_choice(args);
  request.out = args.value("out").value_or("");
  request.view = args.has("view");
  request.screenshot = args.value("screenshot").value_or("");
  request.json = args.value("json").value_or("");
  request.video = args.value("video").value_or("");
  return sessions::run_pipeline(request);
}

}  // namespace

Command run_command() {
  CommandSpec spec;
  spec.name = "run";
  spec.summary = "run a pipeline; write resolved pipeline, metrics, plots and profile";
  spec.positionals = {"PIPELINE"};
  spec.flags = pipeline_flags();
  spec.flags.push_back({"out", "DIR", "output directory (default runs/<name>-<time>)"});
  spec.flags.push_back({"json", "FILE", "also write {episodes, success_rate, mean_time_s} here"});
  spec.flags.push_back({"video", "FILE.mp4", "record entity 0 from the front camera"});
  for (FlagSpec& f : view_flags()) spec.flags.push_back(std::move(f));
  spec.details =
      "DIR receives pipeline.yaml (the fully-resolved pipeline: `ohprl run DIR/pipeline.yaml`\n"
      "repeats the run), metrics.csv, summary.json, plots/*.png, profile.txt and profile.csv.\n"
      "mean_time_s is the mean execution time of the successful episodes, in simulated seconds.\n"
      "Ctrl-C or SIGTERM stops at the next tick and still writes every output.\n"
      "Example: ohprl run pipelines/tasks/press_bell.yaml --policy expert --episodes 100";
  return {spec, run};
}

}  // namespace ohprl::cli
