// ohprl beta-field: a checkpoint's preference gate beta(s) over gripper positions in its task's
// plane, the paper's Fig. 6 (sessions/beta_field_session.h).
#include "apps/ohprl/commands.h"
#include "sessions/beta_field_session.h"

namespace ohprl::cli {
namespace {

int beta_field(const Args& args) {
  sessions::BetaFieldRequest request;
  request.checkpoint = args.positional(0);
  const auto out = args.value("out");
  if (!out) throw UsageError("--out FILE.png is required");
  request.png = *out;
  request.csv = args.value("csv").value_or("");
  request.resolution = static_cast<int>(args.integer("resolution", 4).value_or(60));
  request.pipeline = args.value("pipeline").value_or("");
  request.overrides = set_overrides(args);
  return sessions::beta_field(request);
}

}  // namespace

Command beta_field_command() {
  CommandSpec spec;
  spec.name = "beta-field";
  spec.summary = "plot a checkpoint's preference gate over gripper positions";
  spec.positionals = {"CHECKPOINT|RUN_DIR"};
  spec.flags = {
      {"out", "FILE.png", "where the plot goes (required)"},
      {"csv", "FILE", "also write x,z,beta per cell"},
      {"resolution", "N", "cells across and up (default 60, at most 400)"},
      {"pipeline", "FILE", "pipeline of the checkpoint (default the run's pipeline.yaml)"},
      {"set", "KEY=VALUE", "override a pipeline key", true}};
  spec.details =
      "Resets the run's pipeline once (arm at rest, objects where the seed puts them), then\n"
      "evaluates the gate on that state with the gripper moved over the task's vertical plane\n"
      "(Press Bell: through the bell's axis): velocities zero, the features seen from the\n"
      "gripper (*_from_tcp) following it. Outlines the task's objects.\n"
      "Example: ohprl beta-field runs/press_bell-20261213-101500/checkpoint.safetensors "
      "--out beta.png";
  return {spec, beta_field};
}

}  // namespace ohprl::cli
