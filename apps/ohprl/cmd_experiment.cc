// ohprl experiment: a methods x tasks x seeds matrix of trainings and evaluations
// (sessions/experiment.h): validate prints the cells, run runs what is not done, cell runs one
// (what both backends start), status reads a directory, archive keeps its results without
// checkpoints.
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "apps/ohprl/commands.h"
#include "engine/core/atomic_file.h"
#include "sessions/experiment.h"
#include "sessions/experiment_archive.h"
#include "sessions/experiment_cell.h"
#include "sessions/experiment_curves.h"
#include "sessions/experiment_local.h"
#include "sessions/experiment_results.h"
#include "sessions/experiment_slurm.h"

namespace ohprl::cli {
namespace {

std::string required(const Args& args, const std::string& flag) {
  const auto value = args.value(flag);
  if (!value) throw UsageError("--" + flag + " is required");
  return *value;
}

void print_cells(const sessions::Experiment& e) {
  // variants that name their methods make arms, not a full product of methods and variants
  const bool restricted =
      std::any_of(e.spec.variants.begin(), e.spec.variants.end(),
                  [](const sessions::ExperimentVariant& v) { return !v.methods.empty(); });
  std::cout << e.file << ": " << e.cells.size() << " cells (" << e.spec.tasks.size() << " tasks x "
            << (restricted ? std::to_string(e.arms.size()) + " method arms x "
                           : std::to_string(e.spec.methods.size()) + " methods x " +
                                 (e.spec.variants.empty()
                                      ? std::string()
                                      : std::to_string(e.spec.variants.size()) + " variants x "))
            << e.spec.seeds.size() << " seeds), " << e.spec.steps << " steps each, "
            << e.spec.eval_episodes << " evaluation episodes with seed " << e.spec.eval_seed
            << "\n";
  for (const sessions::ExperimentCell& c : e.cells) {
    std::cout << "  " << c.id;
    for (const ConfigOverride& o : c.overrides) std::cout << "  --set " << o.path << "=" << o.value;
    std::cout << "\n";
  }
}

int status(const std::string& out) {
  const sessions::Experiment e = sessions::load_experiment(out + "/experiment.yaml");
  std::size_t counts[4] = {0, 0, 0, 0};
  for (const sessions::ExperimentCell& c : e.cells) {
    const sessions::CellStatus s = sessions::cell_status(e, c, out);
    ++counts[static_cast<int>(s.state)];
    std::cout << "  " << c.id << "  " << sessions::to_string(s.state) << "  " << s.steps << "/"
              << e.spec.steps << " steps";
    if (s.state == sessions::CellState::failed) std::cout << "  exit " << s.exit_code;
    std::cout << "\n";
  }
  std::cout << e.cells.size() << " cells: " << counts[3] << " done, " << counts[1] << " partial, "
            << counts[2] << " failed, " << counts[0] << " pending\n";
  const std::string queue = sessions::slurm_queue_summary(out);
  if (!queue.empty()) std::cout << queue << "\n";
  return kExitOk;
}

// the experiment as resolved now, --set lines included, in DIR/experiment.yaml: what the cells
// load, whichever backend starts them
std::string write_resolved(const sessions::Experiment& e, const std::string& out) {
  create_directories(out);
  const std::string file = out + "/experiment.yaml";
  write_file_atomically(file, sessions::resolved_experiment_yaml(e));
  return file;
}

int submit_to_slurm(const sessions::Experiment& e, const Args& args, const std::string& out) {
  sessions::SlurmRunRequest request;
  // absolute: the array tasks start wherever the cluster puts them
  request.out = std::filesystem::absolute(out).lexically_normal().string();
  sessions::refuse_if_queued(request.out);  // before the resolved file changes under its cells
  request.experiment_file = write_resolved(e, request.out);
  request.partition = args.value("partition").value_or("");
  request.time = args.value("time").value_or("");
  request.cpus = static_cast<int>(args.integer("cpus", 1).value_or(1));
  request.submit = !args.has("no-submit");
  const sessions::SlurmSubmission s = sessions::run_slurm(e, request);
  if (s.cells.empty()) {
    std::cout << "experiment: all " << e.cells.size() << " cells are done; nothing to submit\n";
    return kExitOk;
  }
  std::cout << "experiment: " << s.cells.size() << " of " << e.cells.size()
            << " cells as one array job: " << s.script << "\n";
  if (s.job_id.empty()) {
    std::cout << "not submitted (--no-submit): sbatch " << s.script << "\n";
  } else {
    std::cout << "submitted slurm job " << s.job_id << "; watch it with `ohprl experiment status "
              << out << "`, then `ohprl experiment collect " << out << "`\n";
  }
  return kExitOk;
}

int experiment(const Args& args) {
  const std::string& action = args.positional(0);
  if (action != "archive" && args.positional_count() > 2) {
    throw UsageError("experiment " + action + ": unexpected argument '" + args.positional(2) + "'");
  }
  if (action == "status") return status(args.positional(1));
  if (action == "collect") {
    const std::string out = args.positional(1);
    const sessions::Experiment e = sessions::load_experiment(out + "/experiment.yaml");
    std::cout << sessions::write_results(e, out) << "results.csv and table.md in " << out << "/\n";
    for (const std::string& png : sessions::write_curves(e, out)) std::cout << png << "\n";
    return kExitOk;
  }
  if (action == "archive") {
    if (args.positional_count() < 3) throw UsageError("experiment archive DIR DEST: name DEST");
    const std::string out = args.positional(1), dest = args.positional(2);
    const int copied = sessions::archive_experiment(out, dest);
    std::cout << "experiment: " << copied << " done cells archived in " << dest
              << "/ (no checkpoints); `ohprl experiment collect " << dest << "` reads them\n";
    return kExitOk;
  }
  const std::string& file = args.positional(1);
  const std::vector<ConfigOverride> overrides = set_overrides(args);
  if (action == "validate") {
    print_cells(sessions::load_experiment(file, overrides));
    return kExitOk;
  }
  if (action == "cell") {
    const sessions::Experiment e = sessions::load_experiment(file, overrides);
    const int workers = static_cast<int>(args.integer("workers", 1).value_or(1));
    return sessions::run_cell(e, sessions::find_cell(e, required(args, "cell")),
                              required(args, "out"), workers);
  }
  if (action != "run") {
    throw UsageError("experiment ACTION is validate, run, cell, status, collect or archive, not '" +
                     action + "'");
  }
  const std::string backend = args.value("backend").value_or("local");
  if (backend != "local" && backend != "slurm") {
    throw UsageError("--backend is local or slurm, not '" + backend + "'");
  }
  const sessions::Experiment e = sessions::load_experiment(file, overrides);
  if (backend == "slurm") return submit_to_slurm(e, args, required(args, "out"));
  for (const char* slurm_only : {"partition", "time", "cpus", "no-submit"}) {
    if (args.has(slurm_only)) {
      throw UsageError(std::string("--") + slurm_only + " is for --backend slurm");
    }
  }
  sessions::LocalRunRequest request;
  request.out = required(args, "out");
  request.jobs = static_cast<int>(args.integer("jobs", 1).value_or(1));
  request.cores = static_cast<int>(args.integer("cores", 1).value_or(0));
  sessions::refuse_if_queued(request.out);  // an array on Slurm would run the same cells
  request.experiment_file = write_resolved(e, request.out);
  return sessions::run_local(e, request);
}

}  // namespace

Command experiment_command() {
  CommandSpec spec;
  spec.name = "experiment";
  spec.summary =
      "a methods x tasks x seeds matrix: validate, run (resumable), status, collect, archive";
  spec.positionals = {"ACTION", "FILE"};
  spec.optional_positionals = {"DEST"};
  spec.flags = {{"out", "DIR", "run, cell: the experiment's directory"},
                {"jobs", "N", "run: cells at a time (default 1)"},
                {"cores", "N", "run: cores to share among the jobs (default the machine's)"},
                {"backend", "B", "run: local (default) or slurm"},
                {"partition", "P", "run --backend slurm: the partition (default the cluster's)"},
                {"time", "T", "run --backend slurm: each cell's time limit, as sbatch --time"},
                {"cpus", "N", "run --backend slurm: CPUs (and workers) per cell (default 1)"},
                {"no-submit", "", "run --backend slurm: write the sbatch script, do not submit"},
                {"cell", "ID", "cell: the cell to run (task/method/seed-S)"},
                {"workers", "W", "cell: worker threads (default 1)"},
                {"set", "KEY=VALUE", "override a key of the experiment file", true}};
  spec.details =
      "  ohprl experiment validate FILE [--set KEY=VALUE]...\n"
      "  ohprl experiment run FILE --out DIR [--jobs N] [--set KEY=VALUE]...\n"
      "  ohprl experiment run FILE --out DIR --backend slurm [--partition P] [--time T]\n"
      "                          [--cpus N] [--no-submit]\n"
      "  ohprl experiment status DIR\n"
      "  ohprl experiment collect DIR\n"
      "  ohprl experiment archive DIR DEST\n"
      "  ohprl experiment cell DIR/experiment.yaml --out DIR --cell ID [--workers W]\n"
      "validate loads the file and every cell's training pipeline and prints the cells. run\n"
      "writes DIR/experiment.yaml (the file resolved, --set applied) and runs each cell that is\n"
      "not done as its own process, N at a time with cores / N workers each: a finished cell\n"
      "is skipped, a killed one resumes from its checkpoint, a failed one is reported with its\n"
      "log (DIR/<cell>/cell.log) and the others go on; Ctrl-C stops every cell cleanly.\n"
      "With --backend slurm, run writes DIR/slurm/experiment.sbatch, an array job with one\n"
      "task per cell that is not done (each runs `ohprl experiment cell` as above, so DIR\n"
      "must be on a file system the nodes share), and submits it with sbatch; status adds\n"
      "the job's queue states.\n"
      "Each cell is DIR/<task>/<method>/seed-<s>/ with train/ (ohprl train's run directory)\n"
      "and eval/ (ohprl eval's outputs). collect writes DIR/results.csv (one row per done\n"
      "cell) and DIR/table.md (per task x method: mean success over seeds with 95% bootstrap\n"
      "and Wilson intervals, execution time, operator share, the paper's figure) and per task\n"
      "DIR/curves_<task>_{success,intervention,length}.png (mean over seeds, 95% band).\n"
      "archive copies what collect reads of each done cell, and what collect wrote, to DEST\n"
      "without checkpoints or buffers (a few hundred kB a cell, to keep in a repository); an\n"
      "archived cell counts as done, so a run into a copy of DEST continues the matrix.\n"
      "Example: "
      "ohprl "
      "experiment run experiments/table2.yaml\n"
      "--out runs/table2 --jobs 2";
  return {spec, experiment};
}

}  // namespace ohprl::cli
