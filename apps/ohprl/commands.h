// The subcommands of `ohprl` and what they share. Each subcommand lives in its own cmd_*.cc.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "apps/ohprl/cli_args.h"
#include "engine/pipeline/pipeline.h"
#include "sessions/session.h"

namespace ohprl::cli {

using sessions::kExitFailure;
using sessions::kExitInterrupted;
using sessions::kExitOk;
using sessions::kExitUsage;

struct Command {
  CommandSpec spec;
  std::function<int(const Args&)> run;
};

Command validate_command();
Command demos_command();
Command train_command();
Command eval_command();
Command beta_field_command();
Command record_rewards_command();
Command reward_classifier_command();
Command profile_command();
Command run_command();
Command systems_command();
Command methods_command();
Command operators_command();
Command experiment_command();
Command encoder_command();
Command keys_command();

/// --view and --screenshot (sessions/live_view.h).
[[nodiscard]] std::vector<FlagSpec> view_flags();
/// Flags that override the pipeline's `run:` section, --mode and --set.
[[nodiscard]] std::vector<FlagSpec> pipeline_flags();
/// Those flags as overrides, in a fixed order, each numeric one checked here (a UsageError
/// naming the flag). `--workers W` with W > 1 also selects the tbb executor unless --executor
/// says otherwise.
[[nodiscard]] std::vector<ConfigOverride> pipeline_overrides(const Args& args);
/// The --set overrides alone.
[[nodiscard]] std::vector<ConfigOverride> set_overrides(const Args& args);
/// The pipeline the first positional argument names (empty without `positional`), its --mode
/// and the flags' overrides.
[[nodiscard]] sessions::PipelineChoice pipeline_choice(const Args& args, bool positional = true);
/// The same where --episodes counts what a recorder keeps, not run.episodes.
[[nodiscard]] sessions::PipelineChoice recording_choice(const Args& args);

/// The whole program: dispatch, errors to messages, exceptions to exit codes.
int run_main(const std::vector<std::string>& argv);

}  // namespace ohprl::cli
