// ohprl methods and ohprl operators: the learning rules a training pipeline can use
// (pipelines/methods/*.yaml, each a learner overlay) and the simulated operator's profiles
// (pipelines/operators/*.yaml), one line each (sessions/inspection.h).
#include <iostream>

#include "apps/ohprl/commands.h"
#include "sessions/inspection.h"

namespace ohprl::cli {
namespace {

int methods(const Args&) {
  std::cout << sessions::methods_listing();
  return kExitOk;
}

}  // namespace

Command methods_command() {
  CommandSpec spec;
  spec.name = "methods";
  spec.summary = "list the learning rules (OHP-RL, the baselines, the ablations) --method picks";
  spec.details =
      "Each is a learner overlay, pipelines/methods/NAME.yaml, merged over a training pipeline\n"
      "(`method: NAME` in the file, or --method NAME); docs/methods.md says what each changes.\n"
      "Example: ohprl train pipelines/press_bell.yaml --method hil_serl --ticks 15000";
  return {spec, methods};
}

namespace {

int operators(const Args&) {
  std::cout << sessions::operators_listing();
  return kExitOk;
}

}  // namespace

Command operators_command() {
  CommandSpec spec;
  spec.name = "operators";
  spec.summary = "list the simulated operator's profiles (expert, realistic, ...) --operator picks";
  spec.details =
      "Each is an overlay of the operator's systems, pipelines/operators/NAME.yaml, merged over a\n"
      "pipeline (`operator: NAME` in the file, or --operator NAME); docs/operators.md says what\n"
      "each sets, why, and how well each does alone.\n"
      "Example: ohprl train pipelines/press_bell.yaml --operator realistic --ticks 15000";
  return {spec, operators};
}

}  // namespace ohprl::cli
