// The subcommands of `ohprl` and what they share. Each subcommand lives in its own cmd_*.cc.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "apps/ohprl/cli_args.h"
#include "engine/pipeline/pipeline.h"

namespace ohprl::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;        // run-time failure
inline constexpr int kExitUsage = 2;          // bad flags or a bad pipeline file
inline constexpr int kExitInterrupted = 130;  // stopped by Ctrl-C or SIGTERM, outputs written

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

/// Flags that override the pipeline's `run:` section, and --set.
[[nodiscard]] std::vector<FlagSpec> pipeline_flags();
/// Those flags as overrides, in a fixed order. `--workers W` with W > 1 also selects the tbb
/// executor unless --executor says otherwise.
[[nodiscard]] std::vector<ConfigOverride> pipeline_overrides(const Args& args);
/// Loads the pipeline named by the first positional argument with the flag overrides.
[[nodiscard]] Pipeline load_from_args(const Args& args);
/// The same with `first` applied before the flags' overrides (which may undo them).
[[nodiscard]] Pipeline load_from_args(const Args& args, std::vector<ConfigOverride> first);

/// The whole program: dispatch, errors to messages, exceptions to exit codes.
int run_main(const std::vector<std::string>& argv);

}  // namespace ohprl::cli
