// An experiment file: a tasks x methods x seeds matrix of training runs, each evaluated, with
// pipeline overrides per task, per method or per cell. Loaded as strictly as a pipeline (every
// mistake a ConfigError with file, line and key), with `--set KEY=VALUE` applied to the file
// first. Each cell is one `ohprl train` + `ohprl eval` in its own directory, whoever runs it
// (sessions/experiment_cell.h: both backends run the same cell code).
//
//   description: "Table II on Press Bell"
//   tasks: [press_bell]                 # pipelines/<task>.yaml
//   methods: [ohp_rl, ohp_rl_fixed_beta]
//   seeds: [0, 1, 2]
//   steps: 15000
//   eval_episodes: 50
//   eval_seed: 4242                     # not a training seed: held-out layouts
//   operators: [expert, realistic]      # optional: every method once per operator profile
//                                       #   (pipelines/operators; absent: the pipelines' own)
//   variants:                           # optional: every method once per variant (Table III)
//     - {name: trajectory}                                       # the pipelines as they are
//     - {name: safe_region, set: ["systems.operator.params.mode=safe_region"]}
//   overrides:                          # --set lines of the training pipeline, in file order
//     - {set: ["run.updates_per_step=2"]}                        # every cell
//     - {task: push_ball, set: ["systems.operator.params.stall_progress=0.01"]}
//     - {task: press_bell, method: silri, set: ["..."]}          # one task x method
//     - {variant: safe_region, set: ["..."]}                     # one variant
//
// A variant's lines come first, then the overrides that apply. A cell of a variant is
// <task>/<method>+<variant>/seed-<s>, and its rows are "<method>+<variant>" in the tables; with
// an operator profile, <method>[+<variant>]@<operator>.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/pipeline/params.h"
#include "engine/pipeline/pipeline.h"

namespace ohprl::sessions {

struct ExperimentOverride {
  std::string task;     // empty: every task
  std::string method;   // empty: every method
  std::string variant;  // empty: every variant
  std::vector<std::string> set;
  template <class V>
  void visit(V& v) {
    v("task", task, Spec("the task these lines apply to; absent: every task"));
    v("method", method, Spec("the method these lines apply to; absent: every method"));
    v("variant", variant, Spec("the variant these lines apply to; absent: every variant"));
    v("set", set, Spec("KEY=VALUE lines for the training pipeline, as --set").required());
  }
};

/// Another axis of the matrix: each method runs once per variant, with the variant's lines.
struct ExperimentVariant {
  std::string name;
  std::vector<std::string> set;
  std::vector<std::string> methods;
  template <class V>
  void visit(V& v) {
    v("name", name, Spec("the variant's name, in cell ids and table rows").required());
    v("set", set, Spec("KEY=VALUE lines for the training pipeline, as --set"));
    v("methods", methods,
      Spec("the methods it applies to (a sweep of one method's setting); absent: every method"));
  }
};

struct ExperimentSpec {
  std::string description;
  std::vector<std::string> tasks;
  std::vector<std::string> methods;
  std::vector<std::string> operators;
  std::vector<std::int64_t> seeds;
  std::int64_t steps = 0;
  std::int64_t eval_episodes = 50;
  std::int64_t eval_seed = 4242;
  std::int64_t demos = 20;
  std::vector<ExperimentVariant> variants;
  std::vector<ExperimentOverride> overrides;
  template <class V>
  void visit(V& v) {
    v("description", description, Spec("what the experiment is for"));
    v("tasks", tasks, Spec("training pipelines: NAME is pipelines/NAME.yaml").required());
    v("methods", methods, Spec("learning rules, as `ohprl methods` lists them").required());
    v("operators", operators,
      Spec("operator profiles, as `ohprl operators` lists them; absent: the pipelines' own"));
    v("seeds", seeds, Spec("training seeds").required().min(0));
    v("steps", steps, Spec("environment steps of each training").required().min(1));
    v("eval_episodes", eval_episodes, Spec("evaluation episodes of each cell").min(1));
    v("eval_seed", eval_seed, Spec("the evaluation's seed, the same for every cell").min(0));
    v("demos", demos, Spec("successful expert episodes recorded into D_p").min(1));
    v("variants", variants, Spec("each method once per variant; absent: one, the pipelines"));
    v("overrides", overrides,
      Spec("pipeline overrides per task, method, variant or a combination"));
  }
};

/// A method, or a method under one variant: a row of the tables, a line of the curves.
struct ExperimentArm {
  std::string method, variant;   // variant empty: none
  std::string operator_profile;  // empty: the pipeline's own operator
  std::string label;             // "<method>", "<method>+<variant>", then "@<operator>" if any
};

/// One training run of the matrix.
struct ExperimentCell {
  std::string id;  // "<task>/<arm label>/seed-<s>", also its directory under the experiment's
  std::string task, method, variant;
  std::string operator_profile;  // empty: the pipeline's own operator
  std::string arm;               // the arm's label
  std::int64_t seed = 0;
  std::string pipeline;                   // the training pipeline file
  std::vector<ConfigOverride> overrides;  // the cell's --set lines, in order
};

struct Experiment {
  std::string file;  // as given
  ExperimentSpec spec;
  std::vector<ExperimentArm> arms;    // method-major, then variant
  std::vector<ExperimentCell> cells;  // task-major, then arm, then seed
};

/// Loads, applies `overrides` (--set on the experiment's own keys) and checks every cell's
/// training pipeline loads with its method and overrides.
[[nodiscard]] Experiment load_experiment(const std::string& path,
                                         const std::vector<ConfigOverride>& overrides = {});

/// The experiment with every key written out (defaults and --set applied): loading it gives the
/// same cells.
[[nodiscard]] std::string resolved_experiment_yaml(const Experiment& experiment);

/// The cell named `id`; a UsageError listing the known ones otherwise.
[[nodiscard]] const ExperimentCell& find_cell(const Experiment& experiment, const std::string& id);

}  // namespace ohprl::sessions
