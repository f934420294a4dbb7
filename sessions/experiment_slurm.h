// The Slurm backend of `ohprl experiment run`: an sbatch array job with one task per cell that
// is not done, each task running the very command the local backend runs
// (`ohprl experiment cell`, output appended to <cell>/cell.log, exit code in <cell>/cell.exit),
// so `status`, `collect` and a later local or Slurm run read and continue the same directory.
// Under <out>/slurm/: cells.txt (the array's cells, line i+1 for task i), experiment.sbatch
// (the script, kept to read or resubmit by hand), jobs (the job ids submitted) and
// <job>_<task>.out (what Slurm itself printed for a task).
#pragma once

#include <string>
#include <vector>

#include "sessions/experiment.h"

namespace ohprl::sessions {

struct SlurmRunRequest {
  std::string experiment_file;  // the resolved file the cells load (<out>/experiment.yaml)
  std::string out;              // absolute: the tasks run wherever Slurm puts them
  std::string binary;           // the ohprl executable the tasks run; empty: this one
  std::string partition;        // empty: the cluster's default
  std::string time;             // a task's limit, as sbatch --time; empty: the partition's
  int cpus = 1;                 // per task, and the cell's workers
  bool submit = true;           // false: write the script only
};

struct SlurmSubmission {
  std::vector<std::string> cells;  // the array's cells, in task order
  std::string script;              // its path
  std::string job_id;              // empty when nothing was submitted
};

/// The sbatch script for `cells` (pure: what run_slurm writes). Its paths are not #SBATCH lines
/// (sbatch splits those at spaces) but sbatch's arguments: sbatch_path_options.
[[nodiscard]] std::string sbatch_script(const SlurmRunRequest& request, const std::string& name,
                                        std::size_t cells);
/// --job-name, --chdir (the experiment's directory: the cells' paths are absolute) and --output
/// (under <out>/slurm/, a % of the path doubled), as sbatch takes them.
[[nodiscard]] std::vector<std::string> sbatch_path_options(const SlurmRunRequest& request,
                                                           const std::string& name);

/// A RuntimeError when the newest job <out>/slurm/jobs names is still queued or running (or
/// squeue cannot say): what either backend checks before touching the directory.
void refuse_if_queued(const std::string& out);

/// Writes <out>/slurm/ for the unfinished cells and submits it with `sbatch`; refuses while a
/// job this directory submitted is still queued or running (a second array would run the same
/// cells twice). A RuntimeError names sbatch's own message when it fails.
SlurmSubmission run_slurm(const Experiment& experiment, const SlurmRunRequest& request);

/// The Slurm view of the newest job <out>/slurm/jobs names: "job 12: 1 running, 3 pending", or
/// empty when there is none or it has left the queue (or squeue is not there).
[[nodiscard]] std::string slurm_queue_summary(const std::string& out);

}  // namespace ohprl::sessions
