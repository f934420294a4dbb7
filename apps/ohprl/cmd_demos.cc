// ohprl demos: record successful episodes of a pipeline's policy (the scripted expert) as a
// demonstration file that prefills D_p.
#include <cstdio>
#include <iostream>
#include <string>

#include "apps/ohprl/commands.h"
#include "apps/ohprl/training.h"
#include "engine/run/stop_signal.h"

namespace ohprl::cli {
namespace {

int demos(const Args& args) {
  install_stop_handlers();
  const Pipeline pipeline = load_from_args(args);
  const auto path = args.value("out");
  if (!path) throw UsageError("--out FILE is required");
  const auto wanted = static_cast<std::size_t>(pipeline.run.episodes > 0 ? pipeline.run.episodes : 20);
  const std::size_t attempts = args.value("max-attempts")
                                   ? static_cast<std::size_t>(std::stoul(*args.value("max-attempts")))
                                   : 5 * wanted;
  const learn::DemoCollector collector = collect_demonstrations(pipeline, wanted, attempts);
  // what was recorded is written even when stopped early
  learn::write_demonstrations(*path, collector.demonstrations());
  std::cout << collector.kept_episodes() << " successful episodes (" << collector.dropped_episodes()
            << " failed, dropped), " << collector.demonstrations().count() << " transitions in "
            << *path << "\n";
  if (collector.kept_episodes() < wanted) {
    const bool interrupted = collector.kept_episodes() + collector.dropped_episodes() < attempts;
    std::cerr << "ohprl demos: " << (interrupted ? "stopped" : "gave up") << " after "
              << collector.kept_episodes() + collector.dropped_episodes() << " episodes with "
              << collector.kept_episodes() << " of " << wanted << " successes\n";
    return interrupted ? kExitInterrupted : kExitFailure;
  }
  return kExitOk;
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
      "Runs the pipeline's policy (usually --policy expert) until --episodes successful episodes\n"
      "(default 20) are recorded; failed ones are dropped. The file names the observation\n"
      "layout and action size; the learner's D_p prefill refuses a file that does not match.\n"
      "Ctrl-C writes the episodes recorded so far.\n"
      "Example: ohprl demos pipelines/tasks/press_bell.yaml --policy expert --episodes 20 --out demos.safetensors";
  return {spec, demos};
}

}  // namespace ohprl::cli
