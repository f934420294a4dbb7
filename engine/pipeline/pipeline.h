// Pipeline files: loading (includes, overrides, strict validation) and writing the resolved form.
//
//   include: base.yaml            # optional: one file or a list, paths relative to this file
//   description: "..."            # optional
//   task: press_bell              # optional: the task (systems/tasks/<task>/) the file runs
//   method: hil_serl              # optional: merges the learner overlay pipelines/methods/<m>.yaml
//   operator: realistic           # optional: merges pipelines/operators/<o>.yaml
//   resolved: true                # a run's pipeline.yaml: method and operator merged in it
//                                 # already (with the --set lines after them): named, not merged
//   run: {entities: 4, ticks: 1000, seed: 1, executor: tbb, workers: 2, policy: expert}
//   policies:                     # optional: alternatives for the system named `policy`
//     expert: {type: press_bell_expert, params: {...}}
//   systems:
//     - name: policy              # optional, defaults to the type; unique
//       type: pd_policy           # registered type name
//       params: {kp: 4.0}         # the type's parameters, strictly checked
//       phase: decide             # optional overrides of the type's declaration
//       period: 1
//       exclusive: false
//       after: [observe]          # optional explicit order
//       before: []
//       enabled: true             # false drops an entry inherited from an include
//   modes:                        # optional: named patches of this file, chosen by the command
//     evaluate:                   #   (`ohprl eval` applies evaluate, `ohprl demos` demonstrate)
//       extends: [other_mode]     #   a mode's patch starts from these modes' patches
//       run: {policy: learned}
//       systems:
//         - {name: operator, enabled: false}
//
// An included file is merged under the including one: maps merge key by key, `systems` entries
// merge by name (a same-named entry patches the inherited one), anything else is replaced.
// With `policies`, run.policy (default: the first listed) becomes the system named `policy`;
// every listed policy is validated. A mode is applied after includes merge and before the
// command line's overrides; modes merge across includes mode by mode, systems by name.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/pipeline/config_node.h"
#include "engine/pipeline/system_registry.h"
#include "engine/schedule/executor.h"
#include "engine/schedule/schedule.h"

namespace ohprl {

/// The `run:` section.
struct RunSettings {
  std::int64_t entities = 1;
  std::int64_t ticks = 1000;
  std::int64_t episodes = 0;  // > 0: run until this many episodes have finished, ignoring ticks
  std::uint64_t seed = 0;
  std::string executor = "serial";
  std::int64_t workers = 1;
  std::string policy;  // which entry of `policies` acts; empty: the first
  // training runs (engine/run/training_run.h): how the learner's systems keep pace
  std::string training = "sync";
  std::int64_t updates_per_step = 1;
  double steps_per_second = 0.0;
  std::int64_t checkpoint_every = 5000;

  template <class V>
  void visit(V& v) {
    v("entities", entities, Spec("environment instances stepped together").range(0, 1 << 20));
    v("ticks", ticks, Spec("ticks to run").min(1));
    v("episodes", episodes,
      Spec("when > 0, run until this many episodes have finished instead of `ticks`").min(0));
    v("seed", seed, Spec("seed of every random stream"));
    v("executor", executor, Spec("how systems are run").one_of({"serial", "tbb"}));
    v("workers", workers, Spec("tbb workers, the calling thread included").range(1, 256));
    v("policy", policy, Spec("the entry of `policies` that becomes the system named policy"));
    v("training", training,
      Spec("ohprl train: sync (learner iterations after each step, reproducible) or async "
           "(the learner on its own thread)")
          .one_of({"sync", "async"}));
    v("updates_per_step", updates_per_step,
      Spec("sync training: learner iterations after each environment step").range(1, 1000));
    v("steps_per_second", steps_per_second,
      Spec("async training: the acting side's pace in environment steps per second (a real "
           "arm's control rate); 0: as fast as it can")
          .min(0));
    v("checkpoint_every", checkpoint_every,
      Spec("ohprl train: environment steps between checkpoints (the last two kept; a killed "
           "run resumes from the newer); 0: only at the end")
          .min(0));
  }
  [[nodiscard]] ExecutorKind executor_kind() const;
};

/// A value set from the command line: `path` is dotted ("run.ticks",
/// "systems.policy.params.kp"), `value` is YAML ("500", "[1, 2]").
struct ConfigOverride {
  std::string path;
  std::string value;
  std::string origin;  // how the user wrote it, for errors ("--ticks abc"); default "--set p=v"
};

struct Pipeline {
  std::string source;              // the file given
  std::vector<std::string> files;  // every file read, includes first
  std::string description;
  std::string task;              // the task named by `task:`, or empty
  std::string method;            // the learner overlay merged (`method:`), or empty
  std::string operator_profile;  // the operator profile merged (`operator:`), or empty
  RunSettings run;
  std::unique_ptr<Schedule> schedule;
  /// Systems in the order the (merged) file lists them, with their loaded parameters.
  struct DeclaredSystem {
    std::string name;
    std::shared_ptr<const ParamSet> params;
  };
  std::vector<DeclaredSystem> declared;
  /// The `policies` alternatives, in file order, with their loaded parameters.
  struct PolicyChoice {
    std::string name;
    std::string type;
    std::shared_ptr<const ParamSet> params;
  };
  std::vector<PolicyChoice> policies;
  std::string mode;                     // the mode applied, or empty
  std::vector<std::string> mode_names;  // the modes the file declares
  ConfigNode modes;                     // their patches as written, for the resolved file
};

/// Loads and validates a pipeline. Every mistake is a ConfigError naming file, line, column and
/// key: YAML syntax, unknown or duplicate keys, missing required keys, wrong types, out-of-range
/// values, unknown system types, include cycles, cyclic schedules, and a component that some
/// system reads but no system writes.
/// `mode` (when not empty) names one of the file's modes to apply; an unknown mode is a
/// ConfigError listing the known ones.
[[nodiscard]] Pipeline load_pipeline(const std::string& path, const SystemRegistry& registry,
                                     const std::vector<ConfigOverride>& overrides = {},
                                     const std::string& mode = "");
/// The same from text; includes resolve relative to the directory of `source_name`.
[[nodiscard]] Pipeline load_pipeline_text(const std::string& text, const std::string& source_name,
                                          const SystemRegistry& registry,
                                          const std::vector<ConfigOverride>& overrides = {},
                                          const std::string& mode = "");

/// The fully-resolved pipeline: no includes, every parameter written out, overrides applied.
/// Loading it alone gives the same schedule, parameters and run settings.
[[nodiscard]] std::string resolved_pipeline_yaml(const Pipeline& pipeline);

/// Parses "path=value" as given to --set.
[[nodiscard]] ConfigOverride parse_override(const std::string& text);

/// Applies one override to a parsed tree ("a.b.c=value"; inside a `systems` list a segment
/// names an entry): how --set reaches a pipeline, and an experiment file.
void apply_override(ConfigNode& root, const ConfigOverride& override_value);

}  // namespace ohprl
